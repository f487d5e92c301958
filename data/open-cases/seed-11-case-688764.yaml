# mtmr crossval --seed 11, case 688764: exact/graph/numeric = incompatible/compatible/-
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 7 constraints
# (the exact witness, `mtmr check`). The 267-rule basis (4 premises over 6 variables, builtin until 2026-12-18) and the builtin rules close it.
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
  - {id: k1, type: relay, robot: v3, between: [v1, v4]}
  - {id: k2, type: centroid, robots: [v2, v3, v6]}
  - {id: k3, type: centroid, robots: [v2, v4]}
  - {id: k4, type: relay, robot: v6, between: [v1, v2]}
  - {id: k5, type: centroid, robots: [v4, v5, v1]}
  - {id: k7, type: relay, robot: v2, between: [v3, v1]}
  - {id: k8, type: relay, robot: v2, between: [v5, v3]}
