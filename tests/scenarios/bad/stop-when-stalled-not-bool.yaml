# expect: integration.stop_when_stalled = yes: must be true or false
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
  stop_when_stalled: yes
