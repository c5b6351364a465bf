# expect: defaults.look_ahead = -0.1: must be > 0
version: 1
name: bad-example
defaults:
  kinematics: unicycle
  look_ahead: -0.1
  safety_radius: 0.2
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
