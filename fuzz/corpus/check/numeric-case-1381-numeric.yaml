# mtmr crossval --seed 1, case 1381: exact/graph/numeric = compatible/incompatible/realized
robots:
  - {id: v1, start: [18.694600000000001, -34.242699999999999], radius: 0}
  - {id: v2, start: [-17.4392, 27.562200000000001], radius: 0}
  - {id: v3, start: [28.584700000000002, -10.754900000000001], radius: 0}
  - {id: v4, start: [-21.065900000000003, 4.5468000000000002], radius: 0}
targets:
  - {id: t1, position: [2.5929000000000002, -16.663800000000002]}
  - {id: t2, position: [28.448, -27.1249]}
tasks:
  - {id: k1, constraints: ["G(t1)", {instance: "R(v2, t1)", value: [13.226900000000001, 33.808]}]}
  - {id: k2, constraints: [{instance: "M(t2, t1, v4)", value: [29.914000000000001, 15.487500000000001]}]}
  - {id: k3, constraints: ["G(t2)", {instance: "R(v3, t2)", value: [-39.485500000000002, 32.146700000000003]}]}
