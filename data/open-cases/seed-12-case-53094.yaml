# mtmr crossval --seed 12, case 53094: exact/graph/numeric = incompatible/compatible/-
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 9 constraints
# (the exact witness, `mtmr check`). The 267-rule basis (4 premises over 6 variables, builtin until 2026-12-18) and the builtin rules close it.
robots:
  - {id: v1}
  - {id: v2}
  - {id: v3}
  - {id: v4}
  - {id: v5}
  - {id: v6}
  - {id: v7}
  - {id: v8}
targets:
  []
tasks:
  - {id: k1, type: centroid, robots: [v2, v6, v7]}
  - {id: k2, type: centroid, robots: [v2, v8]}
  - {id: k4, type: centroid, robots: [v3, v7]}
  - {id: k5, constraints: ["M(v4, v8, v3)", "R(v1, v4)", "C3(v4, v5, v6)"]}
  - {id: k6, constraints: ["C3(v3, v5, v8)", "C3(v1, v3, v2)", "M(v4, v3, v5)"]}
