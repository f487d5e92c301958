robots: [v1]
targets: [t]
tasks:
  - {type: monitor, robot: v1, target: t, range: -5}
