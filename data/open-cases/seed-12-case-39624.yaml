# mtmr crossval --seed 12, case 39624: exact/graph/numeric = incompatible/compatible/-
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 5 constraints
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
  - {id: k1, type: centroid, robots: [v2, v3, v4]}
  - {id: k2, type: centroid, robots: [v7, v6]}
  - {id: k3, type: centroid, robots: [v1, v4, v7]}
  - {id: k4, type: centroid, robots: [v3, v1]}
  - {id: k5, constraints: ["M(v7, v5, v3)", "C2(v8, v4)", "C2(v2, v5)"]}
