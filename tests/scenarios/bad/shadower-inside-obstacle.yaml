# expect: :12:8: shadowers[0].r = 10: the shadower starts at q = f + r e(theta) = (10, 0) inside obstacle obstacles[0] 'rock'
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
obstacles:
  - id: rock
    center: [9, 0.5]
    radius: 2
