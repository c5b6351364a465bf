# expect: shadowees = {id: prey, position: [25, 0], target: [20, 25]}: must be a list of shadowee maps
version: 1
name: bad-example
shadowees:
  id: prey
  position: [25, 0]
  target: [20, 25]
