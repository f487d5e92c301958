# mtmr crossval --cases 200000 --seed 71 --robots 7:8 --tasks 8 --no-numeric --domain data/domains/uav-s8.yaml, case 193660: exact/graph = incompatible/compatible
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 4 constraints over 4 robots and a target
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
  - {id: t1}
  - {id: t2}
  - {id: t3}
tasks:
  - {id: k1, type: monitor, robot: v2, target: t2}
  - {id: k2, type: centroid, robots: [v6, v1]}
  - {id: k3, type: centroid, robots: [v6, v5, v7]}
  - {id: k4, type: centroid, robots: [v4, v5]}
  - {id: k5, constraints: ["M(v3, v4, v1)", "M(v5, t3, v6)"]}
  - {id: k6, type: relay, robot: v1, between: [v6, v7]}
