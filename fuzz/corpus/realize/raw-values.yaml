robots: [{id: a, start: [0, 0]}, {id: b, start: [1, 1]}, {id: c}]
targets: [{id: t, position: [3, 4]}]
tasks:
  - constraints: [{instance: "G(a)", value: [1, 2]}, {instance: "C3(a, b, c)", value: [0, 0]}]
  - constraints: [{instance: "M(a, t, b)", value: [2, -1]}]
