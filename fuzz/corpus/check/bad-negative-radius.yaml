robots: [{id: v1, radius: -1}]
tasks: []
