# expect: :12:8: shadowers[0].r = 10: not allowed for a shadower at infinity
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: bat
    focal_direction: [1, 0]
    chases: prey
    r: 10
