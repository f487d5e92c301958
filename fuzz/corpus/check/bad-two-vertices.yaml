robots: [v1]
obstacles:
  - {id: w, polygon: [[0, 0], [1, 0]]}
tasks: []
