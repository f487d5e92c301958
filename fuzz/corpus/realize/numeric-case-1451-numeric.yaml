# mtmr crossval --seed 1, case 1451: exact/graph/numeric = compatible/incompatible/realized
robots:
  - {id: v1, start: [1.6540000000000001, 10.511600000000001], radius: 0}
  - {id: v2, start: [-0.0080000000000000002, 25.092400000000001], radius: 0}
  - {id: v3, start: [12.2247, -8.2827000000000002], radius: 0}
  - {id: v4, start: [-25.8687, 15.7308], radius: 0}
  - {id: v5, start: [17.581200000000003, -15.593], radius: 0}
  - {id: v6, start: [-18.713800000000003, -10.617700000000001], radius: 0}
targets:
  - {id: t1, position: [6.5145, -21.738300000000002]}
  - {id: t2, position: [-35.969900000000003, -21.734000000000002]}
  - {id: t3, position: [-17.0274, 12.376000000000001]}
tasks:
  - {id: k1, constraints: ["C3(t1, t3, t2)", {instance: "M(t1, t2, v1)", value: [14.603100000000001, -34.874600000000001]}]}
  - {id: k2, constraints: ["R(t2, t3)"]}
  - {id: k3, constraints: [{instance: "M(v5, v2, v1)", value: [-28.897200000000002, -5.5372000000000003]}]}
  - {id: k4, constraints: ["G(t1)", {instance: "R(v6, t1)", value: [-6.8826000000000001, 24.8626]}]}
  - {id: k5, constraints: [{instance: "R(t2, v4)", value: [-32.4178, 14.413600000000001]}, {instance: "R(v2, v6)", value: [-32.5413, 16.3795]}]}
  - {id: k6, constraints: [{instance: "C3(v2, v3, t1)", value: [14.860000000000001, 26.983500000000003]}]}
