robots: [{id: v1, start: [0, 0]}, {id: v2, start: [10, 0]}, {id: r, start: [5, 5]}]
targets: []
tasks:
  - {id: x, type: relay, robot: r, between: [v1, v2], range: 6}
