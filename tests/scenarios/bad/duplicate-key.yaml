# expect: :4:1: name: duplicate key
version: 1
name: bad-example
name: again
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
