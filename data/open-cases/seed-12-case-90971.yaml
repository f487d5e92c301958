# mtmr crossval --seed 12, case 90971: exact/graph/numeric = incompatible/compatible/-
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 7 constraints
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
  - {id: k2, constraints: ["G(v5)"]}
  - {id: k3, type: relay, robot: v4, between: [v5, v7]}
  - {id: k4, constraints: ["M(v3, v1, v7)", "R(v2, v4)", "M(v5, v2, v3)"]}
  - {id: k5, constraints: ["C3(v1, v4, v2)", "M(v2, v3, v1)"]}
