# mtmr crossval --seed 1, case 27920: exact/graph/numeric = incompatible/compatible/proven_infeasible
# Shows: two-premise rules are not enough.  The robot rows of the constraints are dependent,
# but no chain of two-premise rules reaches a duplicate instance.  A three-premise rule does
# (the shipped uav basis has 19): docs/checkers.md.  Crossval.RegressionCasesReplay requires
# the judges to agree; GraphChecker.BoundedRuleSetsMissWhatTheShippedRulesCatch shows the
# two-premise rules (data/domains/uav-p2.yaml) still miss it.
robots:
  - {id: v1}
  - {id: v2}
  - {id: v3}
  - {id: v4}
  - {id: v5}
  - {id: v6}
targets:
  - {id: t1}
  - {id: t2}
  - {id: t3}
tasks:
  - {id: k1, type: relay, robot: v2, between: [v6, t3]}
  - {id: k2, constraints: ["C3(v2, t2, v3)"]}
  - {id: k3, type: centroid, robots: [v4, v6, v3]}
  - {id: k4, constraints: ["M(t2, v5, v4)", "R(t2, v1)"]}
  - {id: k5, type: centroid, robots: [v5, v6]}
