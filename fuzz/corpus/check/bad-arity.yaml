robots: [v1]
tasks:
  - constraints: ["R(v1)"]
