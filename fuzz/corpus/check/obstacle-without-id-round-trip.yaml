robots: [v1]
obstacles:
  - {id:, polygon: [[0, 0], [2, 2], [ 0, 2]]}
tasks: []
