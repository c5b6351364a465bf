# expect: :9:9: shadowers[0].id = prey: duplicate robot id, already used by shadowees[0]
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: prey
    focal_point: [0, 0]
    chases: prey
    r: 10
