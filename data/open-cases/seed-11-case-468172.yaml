# mtmr crossval --seed 11, case 468172: exact/graph/numeric = incompatible/compatible/-
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 6 constraints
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
tasks:
  - {id: k1, constraints: ["M(v1, v2, v5)", "C2(v6, v5)"]}
  - {id: k2, type: relay, robot: v5, between: [v3, v6]}
  - {id: k3, type: centroid, robots: [v2, v3]}
  - {id: k4, type: relay, robot: v4, between: [v1, v6]}
  - {id: k5, type: centroid, robots: [v4, v2, v5]}
