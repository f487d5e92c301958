# mtmr crossval --seed 1, case 158: exact/graph/numeric = compatible/incompatible/realized
robots:
  - {id: v1, start: [8.4664000000000001, -8.2949999999999999], radius: 0}
  - {id: v2, start: [18.6721, -7.3506], radius: 0}
  - {id: v3, start: [-26.9833, -39.313500000000005], radius: 0}
  - {id: v4, start: [-12.235800000000001, -34.615600000000001], radius: 0}
  - {id: v5, start: [32.941600000000001, -25.564300000000003], radius: 0}
  - {id: v6, start: [-19.173400000000001, -0.96720000000000006], radius: 0}
targets:
  - {id: t1, position: [-10.1608, -5.1625000000000005]}
  - {id: t2, position: [-31.444900000000001, 36.841100000000004]}
  - {id: t3, position: [-6.8023000000000007, 29.991600000000002]}
tasks:
  - {id: k1, constraints: ["G(t3)", {instance: "R(v6, t3)", value: [-24.706900000000001, -24.016200000000001]}]}
  - {id: k2, constraints: [{instance: "C2(v5, v2)", value: [5.8632, -8.591800000000001]}]}
  - {id: k3, constraints: ["G(t1)", {instance: "R(v4, t1)", value: [-37.167300000000004, 34.351300000000002]}]}
  - {id: k4, constraints: [{instance: "M(v2, t1, v6)", value: [38.191099999999999, 32.425200000000004]}]}
