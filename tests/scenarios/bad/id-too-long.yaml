# expect: must match [A-Za-z][A-Za-z0-9_]* and be at most 63 characters
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: hxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx
    focal_point: [0, 0]
    chases: prey
    r: 10
