# expect: shadowers[0].gains = [1, 1, 0.1, 10]: must be a map (gains), not a list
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
    gains: [1, 1, 0.1, 10]
