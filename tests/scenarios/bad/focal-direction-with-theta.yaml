# expect: :13:12: shadowers[0].theta = 0: not allowed for a shadower at infinity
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
    distance: 10
    theta: 0
