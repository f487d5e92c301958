# mtmr crossval --seed 1, case 11000: exact/graph/numeric = incompatible/compatible/proven_infeasible
# Shows: the verdict depended on enumeration order.  The 268 two-premise rules reach the
# conflict, but the graph kept one footprint per instance (the first derivation), and
# G(v1) was first built with a larger footprint than its smallest one.  Keeping every
# minimal footprint per instance fixes it with two-premise rules (docs/checkers.md).
# Crossval.RegressionCasesReplay requires the judges to agree.
robots:
  - {id: v1}
  - {id: v2}
  - {id: v3}
targets:
  - {id: t1}
  - {id: t2}
tasks:
  - {id: k1, type: relay, robot: v1, between: [t2, t1]}
  - {id: k2, type: relay, robot: v3, between: [t1, t2]}
  - {id: k3, type: relay, robot: v1, between: [v2, v3]}
  - {id: k4, type: centroid, robots: [v1, v3]}
