# expect: :10:15: shadowees[1].position = [25.8, 0]: overlaps shadowees[0] 'prey' at the start
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
    safety_radius: 0.5
  - id: prey2
    position: [25.8, 0]
    target: [-20, 25]
    safety_radius: 0.5
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
