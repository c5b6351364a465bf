# expect: :6:15: shadowees[0].position = [25, 0]: the shadowee starts at p = (25, 0) inside obstacle obstacles[0] 'rock'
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
    center: [24, 1]
    radius: 2
