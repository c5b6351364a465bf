# expect: :15:10: integration.t_max = 0.1: must be >= integration.step = 0.5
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
  step: 0.5
  t_max: 0.1
