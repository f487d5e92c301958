# The paper's Fig. 1 setting (a centroid task and a monitoring task sharing one
# robot), with a wall that hides the target from the shared robot's start.
# Symbolically compatible (C3(v1, v2, v3) and {G(t1), R(v1, t1)} are
# independent); `mtmr realize` moves v1 around the wall to see t1 while v2 and
# v3 keep the three robots' centroid over the base station.
workspace: {min: [0, 0], max: [200, 200]}
robots:
  - {id: v1, start: [80, 90], radius: 0.5}
  - {id: v2, start: [110, 80], radius: 0.5}
  - {id: v3, start: [105, 120], radius: 0.5}
targets:
  - {id: base, position: [100, 100]}   # the base station
  - {id: t1, position: [150, 100]}     # the monitored target
obstacles:
  - {id: wall, polygon: [[135, 88], [138, 88], [138, 112], [135, 112]]}
tasks:
  - {id: c1, type: centroid, robots: [v1, v2, v3], at: base, tolerance: 1.0}
  - {id: m1, type: monitor, robot: v1, target: t1, range: 25.0, line_of_sight: true}
