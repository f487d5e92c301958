# mtmr crossval --cases 200000 --seed 71 --robots 7:8 --tasks 8 --no-numeric --domain data/domains/uav-s8.yaml, case 119879: exact/graph = incompatible/compatible
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 5 constraints over 5 robots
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
  - {id: k1, type: centroid, robots: [v1, v4, v2]}
  - {id: k2, constraints: ["C3(v2, v5, v3)", "C3(v2, v6, v7)", "M(v2, v6, v1)"]}
  - {id: k4, type: centroid, robots: [v1, v2]}
  - {id: k5, constraints: ["M(v5, v6, v3)"]}
  - {id: k6, type: relay, robot: v2, between: [v4, v7]}
