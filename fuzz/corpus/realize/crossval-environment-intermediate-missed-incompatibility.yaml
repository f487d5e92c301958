# mtmr crossval --seed 1, case 44: exact/graph/numeric = incompatible/compatible/proven_infeasible
# Shows: the graph checker (default graph_environment_nodes=false) cannot derive G(v1) from
# M(t1, t2, v1): the premise C2(t1, t2) is over targets alone and is never built. Exact is right:
# both tasks fix v1 (rows [1/2] and [-1]).
robots:
  - {id: v1}
targets:
  - {id: t1}
  - {id: t2}
tasks:
  - {id: k1, constraints: ["M(v1, t1, t2)"]}
  - {id: k2, constraints: ["M(t1, t2, v1)"]}
