# expect: :13:17: shadowers[0].kinematics = unicycle: not supported for a shadower at infinity
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: bat
    focal_direction: [1, 0]
    chases: prey
    distance: 10
    kinematics: unicycle
    look_ahead: 0.1
    safety_radius: 0.2
