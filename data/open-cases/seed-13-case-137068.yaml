# mtmr crossval --seed 13, case 137068: exact/graph/numeric = incompatible/compatible/-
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
targets:
  []
tasks:
  - {id: k1, type: centroid, robots: [v4, v7]}
  - {id: k2, constraints: ["C2(v5, v1)", "M(v3, v4, v7)"]}
  - {id: k3, constraints: ["C3(v4, v3, v5)"]}
  - {id: k4, type: centroid, robots: [v1, v5, v2]}
  - {id: k5, type: relay, robot: v7, between: [v1, v2]}
