# mtmr crossval --seed 1, case 50104: exact/graph/numeric = incompatible/compatible/proven_infeasible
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
tasks:
  - {id: k1, type: centroid, robots: [v5, v4, v6]}
  - {id: k2, type: relay, robot: v4, between: [v2, t2]}
  - {id: k3, type: relay, robot: v6, between: [v5, t1]}
  - {id: k4, type: centroid, robots: [v2, v5, v3]}
  - {id: k5, constraints: ["R(v3, v5)", "C2(v1, v2)", "C3(v2, v3, v4)"]}
  - {id: k6, constraints: ["C2(t1, t2)", "G(t1)"]}
