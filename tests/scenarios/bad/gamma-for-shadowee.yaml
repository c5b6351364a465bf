# expect: :8:23: shadowees[0].gains.gamma = 0.1: not allowed for a shadowee
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
    gains: {alpha: 1, gamma: 0.1}
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
