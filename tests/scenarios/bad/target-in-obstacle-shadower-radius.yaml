# expect: shadowees[0].target = [20, 25]: target inside obstacle obstacles[0] 'rock' (centre (20, 28), radius 1.5) for shadowers[0] 'hunter'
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
    safety_radius: 2
obstacles:
  - id: rock
    center: [20, 28]
    radius: 1.5
