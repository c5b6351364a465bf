# expect: :12:15: shadowers[0].distance = 0: must be > 0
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
    distance: 0
