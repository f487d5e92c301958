# mtmr crossval --seed 1, case 20040: exact/graph/numeric = incompatible/compatible/proven_infeasible
# Shows: a missed incompatibility. 3 C3(v1,v3,v5) = 2 C2(v1,v2) + 2 C2(v2,v5) + 2 M(v3,t2,v2) over
# the robots: a dependency of four constraints across k1..k4 that no chain of two- or three-premise
# rules turns into a duplicate node. Still wrong with environment nodes and three-premise rules.
# Still disagrees (a known limit, asserted as such by Crossval.RegressionCasesReplay): no
# instance of the five types lies between these four constraints, so no rule chain of any
# premise count reaches a duplicate node. The exact checker is right.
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
