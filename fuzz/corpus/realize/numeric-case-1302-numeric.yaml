# mtmr crossval --seed 1, case 1302: exact/graph/numeric = compatible/incompatible/realized
robots:
  - {id: v1, start: [-37.471800000000002, -27.7959], radius: 0}
  - {id: v2, start: [13.1919, 38.4193], radius: 0}
  - {id: v3, start: [-2.5217000000000001, -5.7819000000000003], radius: 0}
  - {id: v4, start: [-30.485500000000002, 33.003599999999999], radius: 0}
  - {id: v5, start: [-3.6733000000000002, 26.6065], radius: 0}
  - {id: v6, start: [32.982500000000002, -8.1601999999999997], radius: 0}
targets:
  - {id: t1, position: [-9.5155000000000012, 25.1007]}
  - {id: t2, position: [-4.3112000000000004, -30.757800000000003]}
  - {id: t3, position: [36.604300000000002, -16.204599999999999]}
tasks:
  - {id: k1, constraints: [{instance: "R(v4, v1)", value: [-5.8003, 1.2302999999999999]}]}
  - {id: k2, constraints: [{instance: "M(t2, t1, v4)", value: [-6.0089000000000006, -30.640400000000003]}]}
  - {id: k3, constraints: ["G(t3)", {instance: "R(v3, t3)", value: [-31.572600000000001, -9.5544000000000011]}]}
  - {id: k4, constraints: [{instance: "C2(t3, v5)", value: [-32.098100000000002, -8.6971000000000007]}]}
