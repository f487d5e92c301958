# mtmr crossval --cases 10000 --seed 1821099214 --robots 1:6 --targets 3 --tasks 6 --no-numeric (a CI run), case 310: exact/graph = incompatible/compatible
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 6 constraints over 6 robots
# (the exact witness, `mtmr check`). The 267-rule basis (4 premises over 6 variables, builtin until 2026-12-18) and the builtin rules close it.
robots:
  - {id: v1}
  - {id: v2}
  - {id: v3}
  - {id: v4}
  - {id: v5}
  - {id: v6}
targets:
  []
tasks:
  - {id: k1, constraints: ["M(v5, v6, v3)", "M(v2, v6, v1)", "M(v3, v4, v1)"]}
  - {id: k2, constraints: ["C3(v5, v6, v1)"]}
  - {id: k3, type: relay, robot: v6, between: [v4, v5]}
  - {id: k4, type: centroid, robots: [v2, v5]}
