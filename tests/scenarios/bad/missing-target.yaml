# expect: shadowees[0].target: required key is missing
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
