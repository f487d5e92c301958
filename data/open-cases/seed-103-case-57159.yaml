# mtmr crossval --cases 200000 --seed 103 --robots 1:6 --targets 3 --tasks 6 --no-numeric, case 57159: exact/graph = incompatible/compatible
# Open: the 58-rule basis misses this dependency of 5 constraints (the exact witness, `mtmr check`);
# the 141-rule basis of 4 premises over 5 variables and data/domains/uav-p4v6.yaml close it. No test asserts the wrong verdict.
robots:
  - {id: v1}
  - {id: v2}
  - {id: v3}
  - {id: v4}
  - {id: v5}
targets:
  []
tasks:
  - {id: k1, type: relay, robot: v3, between: [v4, v1]}
  - {id: k3, constraints: ["C2(v3, v5)"]}
  - {id: k4, type: relay, robot: v2, between: [v1, v3]}
  - {id: k6, constraints: ["C3(v5, v1, v2)", "M(v4, v5, v1)"]}
