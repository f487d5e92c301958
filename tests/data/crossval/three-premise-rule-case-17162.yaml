# mtmr crossval --seed 1, case 17162: exact/graph/numeric = incompatible/compatible/proven_infeasible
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
  []
tasks:
  - {id: k1, type: relay, robot: v5, between: [v2, v6]}
  - {id: k2, constraints: ["C3(v4, v3, v5)", "C2(v1, v5)", "C3(v6, v4, v2)"]}
  - {id: k4, type: relay, robot: v3, between: [v2, v6]}
  - {id: k5, type: centroid, robots: [v2, v3]}
