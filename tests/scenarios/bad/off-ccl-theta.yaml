# expect: :13:12: shadowers[0].theta = 0.1: not on its camouflage constraint line: must equal the bearing 0 rad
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
    theta: 0.1
