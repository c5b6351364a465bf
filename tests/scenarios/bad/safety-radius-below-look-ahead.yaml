# expect: shadowers[0].safety_radius = 0.05: must be >= look_ahead = 0.1 for a unicycle robot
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
    safety_radius: 0.05
