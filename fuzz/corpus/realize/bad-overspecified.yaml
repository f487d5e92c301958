robots: [v1, v2]
tasks:
  - constraints: ["C2(v1, v2)", "G(v1)", "G(v2)"]
