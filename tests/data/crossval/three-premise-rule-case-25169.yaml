# mtmr crossval --seed 1, case 25169: exact/graph/numeric = incompatible/compatible/proven_infeasible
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
  - {id: k1, type: centroid, robots: [v4, v6, v2]}
  - {id: k3, type: relay, robot: v6, between: [v1, v2]}
  - {id: k4, constraints: ["C3(v3, v4, v1)"]}
  - {id: k5, type: relay, robot: v2, between: [v3, v6]}
  - {id: k6, type: relay, robot: v6, between: [v4, v5]}
