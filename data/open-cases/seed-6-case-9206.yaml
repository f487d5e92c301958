# mtmr crossval --cases 20000 --seed 6 --robots 1:8 --tasks 8 --no-numeric, case 9206: exact/graph = incompatible/compatible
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
  - {id: k1, type: centroid, robots: [v6, v8]}
  - {id: k2, type: centroid, robots: [v3, v7, v5]}
  - {id: k3, type: centroid, robots: [v1, v8, v7]}
  - {id: k5, constraints: ["M(v7, v3, v8)", "C3(v4, v3, v2)"]}
  - {id: k6, constraints: ["R(v6, v4)", "M(v8, v5, v6)", "C2(v1, v2)"]}
