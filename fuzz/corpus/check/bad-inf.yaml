robots: [v1]
targets: [{id: t, position: [0, .inf]}]
tasks: []
