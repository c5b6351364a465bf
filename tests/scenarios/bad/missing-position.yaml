# expect: shadowees[0].position: required key is missing
version: 1
name: bad-example
shadowees:
  - id: prey
    target: [20, 25]
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
