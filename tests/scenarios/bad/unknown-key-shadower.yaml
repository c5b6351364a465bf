# expect: shadowers[0].speed: unknown key; allowed keys here: id, focal_point, focal_direction, distance, chases, r, theta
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
    speed: 3
