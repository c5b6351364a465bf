# expect: :10:22: shadowers[0].focal_direction = [1]: must be a list [dx, dy] of 2 numbers, not of 1
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: bat
    focal_direction: [1]
    chases: prey
    distance: 10
