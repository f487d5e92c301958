# mtmr crossval --seed 13, case 234781: exact/graph/numeric = incompatible/compatible/-
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 4 constraints
# (the exact witness, `mtmr check`). The 267-rule basis (4 premises over 6 variables, builtin until 2026-12-18) and the builtin rules close it. Held out: found after that rule set was chosen.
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
  - {id: k1, type: relay, robot: v5, between: [v3, v1]}
  - {id: k2, type: relay, robot: v5, between: [v6, v7]}
  - {id: k4, type: centroid, robots: [v8, v7, v2]}
  - {id: k5, type: centroid, robots: [v4, v8, v1]}
  - {id: k6, type: centroid, robots: [v8, v1, v3]}
  - {id: k7, constraints: ["C3(v1, v5, v7)"]}
  - {id: k8, type: centroid, robots: [v7, v6, v8]}
