# mtmr crossval --seed 13, case 20123: exact/graph/numeric = incompatible/compatible/-
# Open: the 58-rule basis misses this dependency of 7 constraints (the exact witness, `mtmr check`);
# data/domains/uav-p4v6.yaml closes it. No test asserts the wrong verdict. docs/validation.md, "What is left".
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
  - {id: k1, type: centroid, robots: [v1, v5, v4]}
  - {id: k2, type: centroid, robots: [v6, v1, v2]}
  - {id: k3, type: centroid, robots: [v3, v6]}
  - {id: k4, constraints: ["C3(v3, v7, v8)"]}
  - {id: k6, type: centroid, robots: [v1, v2, v4]}
  - {id: k7, type: centroid, robots: [v1, v8]}
  - {id: k8, type: centroid, robots: [v5, v7]}
