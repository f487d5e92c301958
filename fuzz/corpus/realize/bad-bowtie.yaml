robots: [v1]
obstacles:
  - {id: w, polygon: [[0, 0], [2, 2], [2, 0], [0, 2]]}
tasks: []
