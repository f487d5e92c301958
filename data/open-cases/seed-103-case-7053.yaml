# mtmr crossval --cases 200000 --seed 103 --robots 1:6 --targets 3 --tasks 6 --no-numeric, case 7053: exact/graph = incompatible/compatible
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 5 constraints
# (the exact witness, `mtmr check`). The 267-rule basis (4 premises over 6 variables, builtin until 2026-12-18) and the builtin rules close it.
robots:
  - {id: v1}
  - {id: v2}
  - {id: v3}
  - {id: v4}
  - {id: v5}
targets:
  []
tasks:
  - {id: k1, constraints: ["M(v5, v2, v1)"]}
  - {id: k2, type: centroid, robots: [v3, v4, v5]}
  - {id: k3, constraints: ["R(v4, v5)", "M(v1, v2, v3)"]}
  - {id: k4, constraints: ["C2(v1, v5)"]}
