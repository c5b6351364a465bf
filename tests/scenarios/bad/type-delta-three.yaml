# expect: shadowers[0].gains.delta = [10, 10, 10]: must be a list [dx, dy] of 2 numbers, not of 3
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
    gains: {delta: [10, 10, 10]}
