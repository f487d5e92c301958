# mtmr crossval --seed 1, case 43616: exact/graph/numeric = incompatible/compatible/proven_infeasible
# Known limit of the graph method (docs/checkers.md, "A known limit"): a dependency whose
# partial sums are no instance of the five types, so no rule chain reaches a duplicate node.
robots:
  - {id: v1}
  - {id: v2}
  - {id: v3}
  - {id: v4}
  - {id: v5}
targets:
  - {id: t1}
  - {id: t2}
tasks:
  - {id: k1, type: centroid, robots: [v4, v3]}
  - {id: k2, type: relay, robot: v4, between: [v1, t1]}
  - {id: k3, constraints: ["M(v1, v4, v2)", "C3(v4, v5, t1)", "C3(v2, t2, v4)"]}
  - {id: k4, type: centroid, robots: [v3, v5, v1]}
