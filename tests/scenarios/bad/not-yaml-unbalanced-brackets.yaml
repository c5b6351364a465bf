# expect: :5:1: not valid YAML: end of map flow not found
version: 1
name: bad
shadowees: [{id: prey, position: [25, 0]
