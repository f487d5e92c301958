# mtmr crossval --seed 13, case 166191: exact/graph/numeric = incompatible/compatible/-
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 5 constraints
# (the exact witness, `mtmr check`). The 267-rule basis (data/domains/uav-p4v6.yaml) does not close it; it spans 7 variables (6 robots and a target).
# data/domains/uav-v7.yaml (4 premises over 7 variables) and the builtin rules (5 over 7, since 2026-12-19) close it.
robots:
  - {id: v1}
  - {id: v2}
  - {id: v3}
  - {id: v4}
  - {id: v5}
  - {id: v6}
  - {id: v7}
targets:
  - {id: t1}
  - {id: t2}
tasks:
  - {id: k1, type: centroid, robots: [v6, v1]}
  - {id: k2, type: relay, robot: v5, between: [v4, t1]}
  - {id: k3, constraints: ["M(v3, v6, v7)", "C3(v7, v3, v4)"]}
  - {id: k4, type: centroid, robots: [v2, v5, v3]}
  - {id: k5, type: centroid, robots: [v6, v5, v7]}
  - {id: k6, type: centroid, robots: [v1, v3, v5]}
