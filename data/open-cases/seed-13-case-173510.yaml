# mtmr crossval --seed 13, case 173510: exact/graph/numeric = incompatible/compatible/-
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
  - {id: t1}
  - {id: t2}
  - {id: t3}
tasks:
  - {id: k1, constraints: ["G(v7)", "C3(v6, v5, t2)"]}
  - {id: k2, type: relay, robot: v5, between: [t1, v1]}
  - {id: k3, type: relay, robot: v6, between: [v2, v3]}
  - {id: k4, type: centroid, robots: [v3, v1, v2]}
