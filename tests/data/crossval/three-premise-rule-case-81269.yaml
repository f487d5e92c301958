# mtmr crossval --seed 1, case 81269: exact/graph/numeric = incompatible/compatible/proven_infeasible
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
tasks:
  - {id: k1, type: centroid, robots: [v6, v4, v5]}
  - {id: k2, type: relay, robot: v2, between: [v4, v5]}
  - {id: k3, type: centroid, robots: [v1, v4]}
  - {id: k4, type: centroid, robots: [v2, v5]}
  - {id: k5, constraints: ["C2(v3, v5)"]}
  - {id: k6, constraints: ["C3(v1, v2, v3)", "M(v6, t1, v1)"]}
