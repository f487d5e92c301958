workspace: {min: [0, 0], max: [100, 100]}
robots: [{id: v1, start: [1.5, 2]}, {id: v2, start: [3, 4]}, {id: v3, start: [50, 50]}]
targets: [{id: t1, position: [40, 40]}]
obstacles:
  - {id: w, polygon: [[30, 30], [34, 30], [34, 60], [30, 60]], holes: [[[31, 40], [33, 40], [33, 50]]]}
tasks:
  - {id: m1, type: monitor, robot: v1, target: t1, range: 5}
  - {id: c1, type: centroid, robots: [v1, v2], at: t1, tolerance: 2}
  - {id: r1, type: relay, robot: v3, between: [v1, t1], range: 30, line_of_sight: false}
  - {id: x, constraints: [{instance: "R(v2, v3)", value: [0.1, 0.2]}]}
