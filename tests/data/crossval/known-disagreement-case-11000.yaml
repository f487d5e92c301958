# mtmr crossval --seed 1, case 11000: exact/graph/numeric = incompatible/compatible/proven_infeasible
# Known limit of the graph method (docs/checkers.md, "A known limit"): a dependency whose
# partial sums are no instance of the five types, so no rule chain reaches a duplicate node.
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
