# mtmr crossval --seed 13, case 207270: exact/graph/numeric = incompatible/compatible/-
# Open: the 58-rule basis misses this dependency of 6 constraints (the exact witness, `mtmr check`);
# data/domains/uav-p4v6.yaml does not close it either: it spans 7 robots. No test asserts the wrong verdict. docs/validation.md, "What is left".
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
  - {id: k2, constraints: ["M(v4, v7, v1)", "M(v4, v2, v6)", "G(v4)"]}
  - {id: k3, constraints: ["C3(v7, v2, v3)", "M(v3, v4, v5)"]}
  - {id: k4, type: centroid, robots: [v5, v6, v1]}
