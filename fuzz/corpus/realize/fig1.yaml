# The paper's Fig. 1: three robots hold their centroid over a base station
# while one of them also monitors a target.  One robot is shared: compatible.
robots: [v1, v2, v3]
targets: [base, t1]
tasks:
  - {id: centroid, type: centroid, robots: [v1, v2, v3], at: base}
  - {id: monitor, type: monitor, robot: v1, target: t1}
