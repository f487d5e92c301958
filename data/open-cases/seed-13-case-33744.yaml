# mtmr crossval --seed 13, case 33744: exact/graph/numeric = incompatible/compatible/-
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 5 constraints
# (the exact witness, `mtmr check`). The 267-rule basis (4 premises over 6 variables, builtin until 2026-12-18) and the builtin rules close it. Held out: found after that rule set was chosen.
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
tasks:
  - {id: k1, type: monitor, robot: v7, target: t1}
  - {id: k2, constraints: ["M(v1, v5, v2)"]}
  - {id: k3, constraints: ["M(v6, v4, v5)"]}
  - {id: k4, type: relay, robot: v4, between: [v1, v6]}
  - {id: k5, type: centroid, robots: [v4, v5]}
  - {id: k6, type: centroid, robots: [v4, v2, v6]}
