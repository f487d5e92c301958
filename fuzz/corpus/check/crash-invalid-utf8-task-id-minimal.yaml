robots: [v1]
tasks:
  - {id: "kşÿ", constraints: ["G(v1)"]}
  - {id: k2, constraints: ["G(v1)"]}
