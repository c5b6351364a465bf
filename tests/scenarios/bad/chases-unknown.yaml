# expect: :11:13: shadowers[0].chases = wolf: no shadowee has this id
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: wolf
    r: 10
