# expect: :8:5: shadowees[0].colour: unknown key; allowed keys here: id, position, target
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
    colour: red
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
