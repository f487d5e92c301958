# mtmr crossval --cases 200000 --seed 71 --robots 7:8 --tasks 8 --no-numeric --domain data/domains/uav-s8.yaml, case 168089: exact/graph = incompatible/compatible
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 8 constraints over 8 robots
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
  - {id: k1, type: centroid, robots: [v2, v7]}
  - {id: k2, type: centroid, robots: [v5, v6, v7]}
  - {id: k3, type: centroid, robots: [v2, v3]}
  - {id: k4, constraints: ["C3(v2, v6, v4)"]}
  - {id: k5, constraints: ["M(v6, v1, v7)"]}
  - {id: k6, type: relay, robot: v8, between: [v7, v1]}
  - {id: k7, constraints: ["M(v3, v8, v4)", "M(v2, v6, v5)"]}
