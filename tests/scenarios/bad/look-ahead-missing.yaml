# expect: shadowers[0].look_ahead: required key is missing for a unicycle robot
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
    safety_radius: 0.2
