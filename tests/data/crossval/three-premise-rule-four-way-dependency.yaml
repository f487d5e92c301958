# mtmr crossval --seed 1, case 20040: exact/graph/numeric = incompatible/compatible/proven_infeasible
# Shows: two-premise rules are not enough.  The robot rows of the constraints are dependent,
# but no chain of two-premise rules reaches a duplicate instance.  A three-premise rule does
# (the shipped uav basis has 19): docs/checkers.md.  Crossval.RegressionCasesReplay requires
# the judges to agree; GraphChecker.BoundedRuleSetsMissWhatTheShippedRulesCatch shows the
# two-premise rules (data/domains/uav-p2.yaml) still miss it.
# Example: 3 C3(v1,v3,v5) = 2 C2(v1,v2) + 2 C2(v2,v5) + 2 M(v3,t2,v2) over the robots;
# caught via C2(v5,v2) + G(t2) => C3(v5,t2,v2), then C3(v5,v3,v1) + C3(v5,t2,v2) +
# M(v3,t2,v2) => M(v1,v2,t2), a duplicate of G(t2) + C2(v2,v1) => M(v1,v2,t2).
robots:
  - {id: v1}
  - {id: v2}
  - {id: v3}
  - {id: v4}
  - {id: v5}
targets:
  - {id: t1}
  - {id: t2}
  - {id: t3}
tasks:
  - {id: k1, type: centroid, robots: [v2, v1]}
  - {id: k2, type: centroid, robots: [v5, v1, v3]}
  - {id: k3, constraints: ["C2(v5, v2)", "R(v4, v5)"]}
  - {id: k4, constraints: ["M(v3, t2, v2)"]}
