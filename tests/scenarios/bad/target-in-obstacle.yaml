# expect: :7:13: shadowees[0].target = [20, 25]: target inside obstacle obstacles[0] 'rock'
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
    center: [21, 24]
    radius: 2
