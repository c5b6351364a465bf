# expect: shadowees[0].target = [20, 25]: target on the focal point of shadowers[0] 'hunter'
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: hunter
    focal_point: [20, 25]
    chases: prey
    r: 10
