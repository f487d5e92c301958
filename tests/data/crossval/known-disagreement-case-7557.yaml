# mtmr crossval --seed 1, case 7557: exact/graph/numeric = incompatible/compatible/proven_infeasible
# Known limit of the graph method (docs/checkers.md, "A known limit"): a dependency whose
# partial sums are no instance of the five types, so no rule chain reaches a duplicate node.
robots:
  - {id: v1}
  - {id: v2}
  - {id: v3}
  - {id: v4}
targets:
  - {id: t1}
tasks:
  - {id: k1, type: centroid, robots: [v3, v2]}
  - {id: k2, type: relay, robot: v3, between: [t1, v4]}
  - {id: k3, type: relay, robot: v4, between: [v2, t1]}
  - {id: k4, constraints: ["M(v3, v4, v2)"]}
