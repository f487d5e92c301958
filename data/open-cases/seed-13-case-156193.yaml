# mtmr crossval --seed 13, case 156193: exact/graph/numeric = incompatible/compatible/-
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
  []
tasks:
  - {id: k1, type: relay, robot: v3, between: [v6, v4]}
  - {id: k2, constraints: ["C2(v3, v7)"]}
  - {id: k3, type: centroid, robots: [v6, v1, v3]}
  - {id: k5, constraints: ["C2(v6, v2)"]}
  - {id: k6, constraints: ["C2(v1, v4)", "M(v6, v1, v2)"]}
