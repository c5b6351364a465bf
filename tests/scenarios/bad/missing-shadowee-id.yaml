# expect: :5:5: shadowees[0].id: required key is missing
version: 1
name: bad-example
shadowees:
  - position: [25, 0]
    target: [20, 25]
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
