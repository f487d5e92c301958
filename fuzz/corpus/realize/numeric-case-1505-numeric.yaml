# mtmr crossval --seed 1, case 1505: exact/graph/numeric = incompatible/compatible/proven_infeasible
robots:
  - {id: v1, start: [-20.136800000000001, 33.736499999999999], radius: 0}
targets:
  - {id: t1, position: [-16.119400000000002, -24.133900000000001]}
  - {id: t2, position: [-21.260200000000001, 2.0444]}
  - {id: t3, position: [-36.466100000000004, 13.005100000000001]}
tasks:
  - {id: k1, constraints: ["R(t3, t2)", "C2(t2, t3)"]}
  - {id: k2, constraints: [{instance: "M(t3, t1, v1)", value: [18.0718, -36.215600000000002]}]}
  - {id: k3, constraints: ["G(t1)", {instance: "R(v1, t1)", value: [21.2059, -12.0158]}]}
