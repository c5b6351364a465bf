# expect: :11:18: shadowers[0].focal_point = [0, 0]: not allowed with focal_direction
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: bat
    focal_direction: [1, 0]
    focal_point: [0, 0]
    chases: prey
    distance: 10
