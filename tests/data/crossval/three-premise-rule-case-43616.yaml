# mtmr crossval --seed 1, case 43616: exact/graph/numeric = incompatible/compatible/proven_infeasible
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
targets:
  - {id: t1}
  - {id: t2}
tasks:
  - {id: k1, type: centroid, robots: [v4, v3]}
  - {id: k2, type: relay, robot: v4, between: [v1, t1]}
  - {id: k3, constraints: ["M(v1, v4, v2)", "C3(v4, v5, t1)", "C3(v2, t2, v4)"]}
  - {id: k4, type: centroid, robots: [v3, v5, v1]}
