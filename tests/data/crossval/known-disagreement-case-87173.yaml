# mtmr crossval --seed 1, case 87173: exact/graph/numeric = incompatible/compatible/proven_infeasible
# Known limit of the graph method (docs/checkers.md, "A known limit"): a dependency whose
# partial sums are no instance of the five types, so no rule chain reaches a duplicate node.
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
