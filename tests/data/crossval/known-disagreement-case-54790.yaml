# mtmr crossval --seed 1, case 54790: exact/graph/numeric = incompatible/compatible/proven_infeasible
# Known limit of the graph method (docs/checkers.md, "A known limit"): a dependency whose
# partial sums are no instance of the five types, so no rule chain reaches a duplicate node.
robots:
  - {id: v1}
  - {id: v2}
targets:
  - {id: t1}
  - {id: t2}
tasks:
  - {id: k2, constraints: ["M(t1, t2, v2)", "G(t1)"]}
  - {id: k3, type: centroid, robots: [v1, v2]}
  - {id: k4, type: relay, robot: v1, between: [t1, t2]}
