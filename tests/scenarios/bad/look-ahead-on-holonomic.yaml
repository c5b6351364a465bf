# expect: shadowers[0].look_ahead = 0.1: only a unicycle robot has it (kinematics: unicycle); this robot is holonomic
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
    look_ahead: 0.1
