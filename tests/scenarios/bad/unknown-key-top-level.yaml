# expect: :8:1: obstacle: unknown key; allowed keys here: version, name,
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
obstacle:
  - id: rock
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
