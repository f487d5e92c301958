robots: [a, b]
tasks:
  - {type: centroid, robots: [a, b], at: base}
