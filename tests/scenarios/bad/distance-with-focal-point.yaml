# expect: :13:15: shadowers[0].distance = 10: only a shadower at infinity has it
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: bat
    focal_point: [0, 0]
    chases: prey
    r: 10
    distance: 10
