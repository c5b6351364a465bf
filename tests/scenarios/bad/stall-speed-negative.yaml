# expect: integration.stall_speed = -0.01: must be > 0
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
integration:
  stall_speed: -0.01
