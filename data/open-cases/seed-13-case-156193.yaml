# mtmr crossval --seed 13, case 156193: exact/graph/numeric = incompatible/compatible/-
# Open: the 58-rule basis misses this dependency of 5 constraints (the exact witness, `mtmr check`);
# data/domains/uav-p4v6.yaml closes it. No test asserts the wrong verdict. docs/validation.md, "What is left".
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
  - {id: k1, type: relay, robot: v3, between: [v6, v4]}
  - {id: k2, constraints: ["C2(v3, v7)"]}
  - {id: k3, type: centroid, robots: [v6, v1, v3]}
  - {id: k5, constraints: ["C2(v6, v2)"]}
  - {id: k6, constraints: ["C2(v1, v4)", "M(v6, v1, v2)"]}
