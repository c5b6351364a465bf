# expect: shadowers[0].focal_point: required key is missing
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: hunter
    chases: prey
    r: 10
