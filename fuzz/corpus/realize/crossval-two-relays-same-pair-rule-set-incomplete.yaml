# mtmr crossval --seed 1, case 533: exact/graph/numeric = incompatible/compatible/proven_infeasible
# Shows: the shipped two-premise rule set is incomplete. M(t3, v1, v2) and M(t1, v1, v2) have the
# same robot row (v1: 1/2, v2: -1), so the setting is incompatible; deriving one from the other
# needs the three-premise rule M(A,B,C) + G(A) + G(D) => M(D,B,C). The graph checker misses it even
# with graph_environment_nodes=true; with DeriveRules(max_premises=3) (16,948 rules) it agrees.
robots:
  - {id: v1}
  - {id: v2}
targets:
  - {id: t1}
  - {id: t2}
  - {id: t3}
tasks:
  - {id: k1, type: relay, robot: v2, between: [t3, v1]}
  - {id: k2, type: relay, robot: v2, between: [t1, v1]}
