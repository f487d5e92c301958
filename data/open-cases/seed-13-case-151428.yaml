# mtmr crossval --seed 13, case 151428: exact/graph/numeric = incompatible/compatible/-
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 8 constraints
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
  - {id: k1, type: centroid, robots: [v1, v3, v7]}
  - {id: k2, constraints: ["M(v4, v5, v3)"]}
  - {id: k3, type: centroid, robots: [v6, v1, v4]}
  - {id: k4, constraints: ["C2(v2, v5)", "M(v7, v4, v6)", "M(v3, v7, v2)"]}
  - {id: k6, type: relay, robot: v1, between: [v7, v2]}
  - {id: k7, type: relay, robot: v5, between: [v7, v1]}
