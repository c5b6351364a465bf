# expect: shadowers[0].r = 10: the shadower starts at q = f + r e(theta) = (10, 0) inside obstacle obstacles[0] 'rock' (centre (10, 1.8), radius 1): |z - o| = 1.8 must be > ro + d = 2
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
    safety_radius: 1
obstacles:
  - id: rock
    center: [10, 1.8]
    radius: 1
