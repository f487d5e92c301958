robots: [v1]
obstacles:
  - {id: w, polygon: [[0, 0], [4, 0], [4, 4], [0, 4]],
     holes: [[[10, 10], [11, 10], [11, 11]]]}
tasks: []
