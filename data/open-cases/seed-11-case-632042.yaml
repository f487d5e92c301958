# mtmr crossval --seed 11, case 632042: exact/graph/numeric = incompatible/compatible/-
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 4 constraints
# (the exact witness, `mtmr check`). The 267-rule basis (4 premises over 6 variables, builtin until 2026-12-18) and the builtin rules close it.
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
  - {id: k1, constraints: ["C3(v1, t3, v4)", "M(t1, v1, v2)"]}
  - {id: k2, constraints: ["M(v5, v3, v2)"]}
  - {id: k3, type: centroid, robots: [v3, v6]}
  - {id: k4, constraints: ["C3(v4, v5, v3)"]}
  - {id: k5, constraints: ["G(t2)"]}
