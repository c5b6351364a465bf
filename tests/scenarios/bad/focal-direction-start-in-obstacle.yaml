# expect: :12:15: shadowers[0].distance = 10: the shadower starts at q = p - distance d =
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: bat
    focal_direction: [3, 4]
    chases: prey
    distance: 10
obstacles:
  - id: rock
    center: [19, -8]
    radius: 1
