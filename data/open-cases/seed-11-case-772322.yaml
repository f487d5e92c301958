# mtmr crossval --seed 11, case 772322: exact/graph/numeric = incompatible/compatible/-
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 4 constraints
# (the exact witness, `mtmr check`). The 267-rule basis (4 premises over 6 variables, builtin until 2026-12-18) and the builtin rules close it.
robots:
  - {id: v1}
  - {id: v2}
  - {id: v3}
  - {id: v4}
  - {id: v5}
targets:
  - {id: t1}
tasks:
  - {id: k1, constraints: ["M(v5, t1, v2)"]}
  - {id: k2, constraints: ["C3(v2, t1, v1)", "C3(v2, v3, v5)"]}
  - {id: k3, type: centroid, robots: [v3, v4, v5]}
  - {id: k4, type: relay, robot: v1, between: [v2, v3]}
