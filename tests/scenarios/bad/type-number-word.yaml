# expect: :13:20: shadowers[0].gains.alpha = fast: must be a number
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
    gains: {alpha: fast}
