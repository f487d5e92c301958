# mtmr crossval --seed 1, case 87173: exact/graph/numeric = incompatible/compatible/proven_infeasible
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
targets:
  []
tasks:
  - {id: k1, type: relay, robot: v4, between: [v2, v3]}
  - {id: k3, constraints: ["M(v1, v4, v2)", "M(v1, v2, v3)"]}
  - {id: k4, type: centroid, robots: [v3, v4, v1]}
  - {id: k5, type: centroid, robots: [v3, v4]}
