# mtmr crossval --seed 12, case 39624: exact/graph/numeric = incompatible/compatible/-
# Open: the 58-rule basis misses this dependency of 5 constraints (the exact witness, `mtmr check`);
# no test asserts the wrong verdict. docs/validation.md, "What is left".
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
  - {id: k1, type: centroid, robots: [v2, v3, v4]}
  - {id: k2, type: centroid, robots: [v7, v6]}
  - {id: k3, type: centroid, robots: [v1, v4, v7]}
  - {id: k4, type: centroid, robots: [v3, v1]}
  - {id: k5, constraints: ["M(v7, v5, v3)", "C2(v8, v4)", "C2(v2, v5)"]}
