# mtmr crossval --seed 13, case 137068: exact/graph/numeric = incompatible/compatible/-
# Open: the 58-rule basis misses this dependency of 4 constraints (the exact witness, `mtmr check`);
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
  - {id: k1, type: centroid, robots: [v4, v7]}
  - {id: k2, constraints: ["C2(v5, v1)", "M(v3, v4, v7)"]}
  - {id: k3, constraints: ["C3(v4, v3, v5)"]}
  - {id: k4, type: centroid, robots: [v1, v5, v2]}
  - {id: k5, type: relay, robot: v7, between: [v1, v2]}
