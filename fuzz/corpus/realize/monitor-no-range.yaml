robots: [{id: v1, start: [0, 0]}]
targets: [{id: t1, position: [5, 0]}]
tasks:
  - {id: m, type: monitor, robot: v1, target: t1}
