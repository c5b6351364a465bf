# expect: shadowees[0].position = [25, 0, 3]: must be a list [x, y] of 2 numbers, not of 3
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0, 3]
    target: [20, 25]
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
