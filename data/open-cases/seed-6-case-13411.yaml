# mtmr crossval --cases 20000 --seed 6 --robots 1:8 --tasks 8 --no-numeric, case 13411: exact/graph = incompatible/compatible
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
  - {id: k1, type: relay, robot: v1, between: [v8, v7]}
  - {id: k2, type: relay, robot: v5, between: [v2, v7]}
  - {id: k3, type: relay, robot: v6, between: [v5, v3]}
  - {id: k5, type: centroid, robots: [v5, v6]}
  - {id: k6, constraints: ["M(v8, v6, v4)", "M(v7, v5, v8)"]}
  - {id: k7, constraints: ["C3(v5, v2, v3)", "C3(v4, v1, v7)", "R(v1, v3)"]}
