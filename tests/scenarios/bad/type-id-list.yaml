# expect: shadowers[0].id = [hunter]: must be a string, not a list
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: [hunter]
    focal_point: [0, 0]
    chases: prey
    r: 10
