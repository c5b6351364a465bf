# expect: shadowees[0].target = {x: 20, y: 25}: must be a list [x, y] of 2 numbers, not a map
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: {x: 20, y: 25}
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
