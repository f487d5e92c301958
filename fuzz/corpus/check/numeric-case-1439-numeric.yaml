# mtmr crossval --seed 1, case 1439: exact/graph/numeric = incompatible/compatible/proven_infeasible
robots:
  - {id: v1, start: [32.258800000000001, -8.5767000000000007], radius: 0}
targets:
  - {id: t1, position: [-18.063800000000001, 6.4965000000000002]}
  - {id: t2, position: [31.775500000000001, -13.6662]}
  - {id: t3, position: [-36.058199999999999, 14.952100000000002]}
tasks:
  - {id: k1, constraints: [{instance: "M(t1, t2, v1)", value: [-8.0448000000000004, 2.6805000000000003]}]}
  - {id: k2, constraints: ["C2(t3, t2)", {instance: "M(v1, t1, t2)", value: [6.3055000000000003, 21.5047]}]}
