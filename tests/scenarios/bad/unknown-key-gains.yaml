# expect: :13:23: shadowers[0].gains.kappa: unknown key; allowed keys here: alpha, beta, gamma, delta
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
    gains: {alpha: 1, kappa: 2}
