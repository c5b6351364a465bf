# expect: :10:22: shadowers[0].focal_direction = [0, 0]: must be a non-zero direction [dx, dy]
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: bat
    focal_direction: [0, 0]
    chases: prey
    distance: 10
