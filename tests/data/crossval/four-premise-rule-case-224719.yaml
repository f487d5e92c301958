# mtmr crossval --seed 11, case 224719: exact/graph/numeric = incompatible/compatible/-
# Shows: three-premise rules are not enough.  Five constraints over four robots are dependent
# (the exact witness: 51/8 C3(v3,v1,v2) + 5/4 M(t2,v2,v3) - 7/4 M(v3,v1,v4) - 21/4 C3(v4,v2,v1)
# + M(v1,t1,v2) = 0), and no chain of rules with at most 3 premises (over 5 or 6 variables)
# reaches a duplicate instance.  A four-premise rule over four variables does: the shipped uav
# basis has nine (docs/checkers.md).  Crossval.RegressionCasesReplay requires the judges to
# agree; GraphChecker.BoundedRuleSetsMissWhatTheShippedRulesCatch shows the 3-premise basis
# (data/domains/uav-p3.yaml) still misses it.
robots:
  - {id: v1}
  - {id: v2}
  - {id: v3}
  - {id: v4}
targets:
  - {id: t1}
  - {id: t2}
tasks:
  - {id: k1, type: centroid, robots: [v3, v1, v2]}
  - {id: k2, type: relay, robot: v3, between: [t2, v2]}
  - {id: k3, type: relay, robot: v4, between: [v3, v1]}
  - {id: k4, type: centroid, robots: [v4, v2, v1]}
  - {id: k5, type: relay, robot: v2, between: [v1, t1]}
