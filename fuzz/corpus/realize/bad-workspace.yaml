workspace: {min: [10, 0], max: [0, 10]}
robots: [v1]
tasks: []
