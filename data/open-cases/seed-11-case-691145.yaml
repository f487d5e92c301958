# mtmr crossval --seed 11, case 691145: exact/graph/numeric = incompatible/compatible/-
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 5 constraints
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
  - {id: k1, constraints: ["C2(v6, v1)"]}
  - {id: k2, type: centroid, robots: [v6, v4, v3]}
  - {id: k3, constraints: ["C3(v4, v1, v2)", "M(v3, v2, v5)", "C2(v5, v4)"]}
