# expect: shadowers[0].heading = [1, 0]: must be a number, not a list
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
    kinematics: unicycle
    look_ahead: 0.1
    safety_radius: 0.2
    heading: [1, 0]
