# mtmr crossval --seed 13, case 173510: exact/graph/numeric = incompatible/compatible/-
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
  - {id: t1}
  - {id: t2}
  - {id: t3}
tasks:
  - {id: k1, constraints: ["G(v7)", "C3(v6, v5, t2)"]}
  - {id: k2, type: relay, robot: v5, between: [t1, v1]}
  - {id: k3, type: relay, robot: v6, between: [v2, v3]}
  - {id: k4, type: centroid, robots: [v3, v1, v2]}
