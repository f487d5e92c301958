robots: [{id: v1, start: [.nan, 0]}]
tasks: []
