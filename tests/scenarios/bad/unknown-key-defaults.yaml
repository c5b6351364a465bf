# expect: defaults.radius: unknown key; allowed keys here: gains, safety_radius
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
defaults:
  radius: 1
