# expect: :9:5: shadowers[0].distance: required key is missing
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: bat
    focal_direction: [1, 1]
    chases: prey
