# mtmr crossval --seed 12, case 35909: exact/graph/numeric = incompatible/compatible/-
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 8 constraints
# (the exact witness, `mtmr check`). The 267-rule basis (4 premises over 6 variables, builtin until 2026-12-18) and the builtin rules close it.
robots:
  - {id: v1}
  - {id: v2}
  - {id: v3}
  - {id: v4}
  - {id: v5}
  - {id: v6}
  - {id: v7}
targets:
  []
tasks:
  - {id: k1, constraints: ["M(v4, v7, v2)"]}
  - {id: k2, constraints: ["M(v6, v3, v5)", "M(v3, v5, v4)", "C3(v5, v1, v2)"]}
  - {id: k3, type: centroid, robots: [v3, v4]}
  - {id: k4, constraints: ["M(v7, v6, v3)"]}
  - {id: k5, type: centroid, robots: [v4, v1]}
  - {id: k7, type: relay, robot: v6, between: [v2, v3]}
