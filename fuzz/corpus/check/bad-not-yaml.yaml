robots: [v1
tasks: {