# mtmr crossval --seed 12, case 76633: exact/graph/numeric = incompatible/compatible/-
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
  - {id: v8}
targets:
  []
tasks:
  - {id: k1, constraints: ["C2(v8, v2)", "C3(v7, v8, v4)"]}
  - {id: k3, constraints: ["M(v4, v2, v5)", "G(v1)", "M(v7, v2, v3)"]}
  - {id: k5, type: relay, robot: v8, between: [v5, v3]}
  - {id: k7, constraints: ["M(v3, v1, v2)", "M(v5, v6, v8)"]}
  - {id: k8, type: relay, robot: v3, between: [v5, v4]}
