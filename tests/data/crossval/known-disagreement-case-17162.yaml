# mtmr crossval --seed 1, case 17162: exact/graph/numeric = incompatible/compatible/proven_infeasible
# Known limit of the graph method (docs/checkers.md, "A known limit"): a dependency whose
# partial sums are no instance of the five types, so no rule chain reaches a duplicate node.
robots:
  - {id: v1}
  - {id: v2}
  - {id: v3}
  - {id: v4}
  - {id: v5}
  - {id: v6}
targets:
  []
tasks:
  - {id: k1, type: relay, robot: v5, between: [v2, v6]}
  - {id: k2, constraints: ["C3(v4, v3, v5)", "C2(v1, v5)", "C3(v6, v4, v2)"]}
  - {id: k4, type: relay, robot: v3, between: [v2, v6]}
  - {id: k5, type: centroid, robots: [v2, v3]}
