# expect: :6:20: shadowees[0].position[1] = -.inf: must be finite
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, -.inf]
    target: [20, 25]
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
