# mtmr crossval --seed 11, case 776887: exact/graph/numeric = incompatible/compatible/-
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 7 constraints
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
tasks:
  - {id: k1, type: relay, robot: v5, between: [t2, v6]}
  - {id: k2, type: relay, robot: v1, between: [v3, v2]}
  - {id: k3, type: relay, robot: v3, between: [v2, v4]}
  - {id: k4, constraints: ["M(t2, v2, v6)", "M(v5, t2, v1)"]}
  - {id: k5, type: centroid, robots: [v1, v2, v4]}
  - {id: k6, type: relay, robot: v5, between: [v4, t2]}
