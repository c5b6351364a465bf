# expect: shadowees[0].position = [25, 0]: on the focal point of shadowers[0] 'hunter', which chases it: S = |p - f|^2 / 2 = 0 must be > 0
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: hunter
    focal_point: [25, 0]
    chases: prey
    r: 10
