# mtmr crossval --cases 200000 --seed 103 --robots 1:6 --targets 3 --tasks 6 --no-numeric, case 37255: exact/graph = incompatible/compatible
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 4 constraints
# (the exact witness, `mtmr check`). The 267-rule basis (4 premises over 6 variables, builtin until 2026-12-18) and the builtin rules close it.
robots:
  - {id: v1}
  - {id: v2}
  - {id: v3}
  - {id: v4}
  - {id: v5}
targets:
  - {id: t1}
  - {id: t2}
  - {id: t3}
tasks:
  - {id: k1, type: relay, robot: v1, between: [v4, v2]}
  - {id: k2, constraints: ["C2(v1, v2)"]}
  - {id: k3, type: relay, robot: v4, between: [v5, t1]}
  - {id: k4, type: centroid, robots: [v2, v3, v4]}
  - {id: k5, type: relay, robot: v2, between: [v3, t1]}
