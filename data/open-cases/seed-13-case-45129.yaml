# mtmr crossval --seed 13, case 45129: exact/graph/numeric = incompatible/compatible/-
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
  - {id: k1, type: centroid, robots: [v3, v5, v2]}
  - {id: k2, constraints: ["C2(v5, v6)"]}
  - {id: k6, type: centroid, robots: [v6, v1, v4]}
  - {id: k7, constraints: ["C2(v3, v4)", "C3(v5, v7, v1)"]}
  - {id: k8, type: relay, robot: v6, between: [v7, v3]}
