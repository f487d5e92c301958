# mtmr crossval --seed 1, case 27920: exact/graph/numeric = incompatible/compatible/proven_infeasible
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
  - {id: t1}
  - {id: t2}
  - {id: t3}
tasks:
  - {id: k1, type: relay, robot: v2, between: [v6, t3]}
  - {id: k2, constraints: ["C3(v2, t2, v3)"]}
  - {id: k3, type: centroid, robots: [v4, v6, v3]}
  - {id: k4, constraints: ["M(t2, v5, v4)", "R(t2, v1)"]}
  - {id: k5, type: centroid, robots: [v5, v6]}
