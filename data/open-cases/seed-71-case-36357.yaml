# mtmr crossval --cases 200000 --seed 71 --robots 7:8 --tasks 8 --no-numeric --domain data/domains/uav-s8.yaml, case 36357: exact/graph = incompatible/compatible
# Found as a miss of the former builtin 58-rule basis (data/domains/uav-s8.yaml): a dependency of 5 constraints over 7 robots
# (the exact witness, `mtmr check`). Held out (found 2026-12-18, evening). The 267-rule basis (data/domains/uav-p4v6.yaml) does not close it; it spans 7 variables.
# data/domains/uav-v7.yaml (4 premises over 7 variables) and the builtin rules (5 over 7, since 2026-12-19) close it.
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
  - {id: k1, type: centroid, robots: [v3, v5, v4]}
  - {id: k2, type: centroid, robots: [v6, v3, v7]}
  - {id: k3, type: centroid, robots: [v2, v6]}
  - {id: k4, type: relay, robot: v7, between: [v1, v5]}
  - {id: k5, type: relay, robot: v6, between: [v4, v2]}
  - {id: k6, type: centroid, robots: [v2, v1, v3]}
  - {id: k7, type: centroid, robots: [v1, v5, v2]}
