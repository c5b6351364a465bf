# expect: shadowees[0].safety_radius = 0.1: must be >= look_ahead = 0.15 for a unicycle robot
version: 1
name: bad-example
defaults:
  kinematics: unicycle
  look_ahead: 0.15
  safety_radius: 0.1
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
    safety_radius: 0.2
