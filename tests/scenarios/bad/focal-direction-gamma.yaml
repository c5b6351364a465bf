# expect: :13:30: shadowers[0].gains.gamma = 0.1: not allowed for a shadower at infinity
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: bat
    focal_direction: [1, 0]
    chases: prey
    distance: 10
    gains: {alpha: 1, gamma: 0.1}
