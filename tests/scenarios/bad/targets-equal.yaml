# expect: :10:13: shadowees[1].target = [20, 25]: targets too close together
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
  - id: prey2
    position: [-25, 0]
    target: [20, 25]
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
