# mtmr crossval --seed 13, case 207270: exact/graph/numeric = incompatible/compatible/-
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 6 constraints
# (the exact witness, `mtmr check`). The 267-rule basis (data/domains/uav-p4v6.yaml) does not close it; it spans 7 variables (7 robots).
# The builtin rules (5 premises over 7 variables, since 2026-12-19) close it (GraphChecker.BuiltinBasisClosesEveryOpenCase).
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
  - {id: k2, constraints: ["M(v4, v7, v1)", "M(v4, v2, v6)", "G(v4)"]}
  - {id: k3, constraints: ["C3(v7, v2, v3)", "M(v3, v4, v5)"]}
  - {id: k4, type: centroid, robots: [v5, v6, v1]}
