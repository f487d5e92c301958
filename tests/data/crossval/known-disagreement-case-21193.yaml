# mtmr crossval --seed 1, case 21193: exact/graph/numeric = incompatible/compatible/proven_infeasible
# Known limit of the graph method (docs/checkers.md, "A known limit"): a dependency whose
# partial sums are no instance of the five types, so no rule chain reaches a duplicate node.
robots:
  - {id: v1}
  - {id: v2}
  - {id: v3}
  - {id: v4}
  - {id: v5}
targets:
  []
tasks:
  - {id: k1, type: centroid, robots: [v4, v1, v2]}
  - {id: k2, type: centroid, robots: [v3, v4, v5]}
  - {id: k3, type: relay, robot: v5, between: [v1, v4]}
  - {id: k4, type: relay, robot: v4, between: [v2, v5]}
  - {id: k5, constraints: ["R(v4, v3)"]}
