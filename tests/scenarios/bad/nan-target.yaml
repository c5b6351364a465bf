# expect: :7:14: shadowees[0].target[0] = .nan: must be finite
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [.nan, 25]
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
