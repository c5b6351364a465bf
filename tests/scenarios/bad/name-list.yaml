# expect: name = [a, b]: must be a string, not a list
version: 1
name: [a, b]
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
