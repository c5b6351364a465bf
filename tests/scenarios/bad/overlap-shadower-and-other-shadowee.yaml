# expect: shadowers[0].r = 10: overlaps shadowees[1] 'prey2' at the start: |z_A - z_B| = 0 must be > d_A + d_B = 0
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
  - id: prey2
    position: [10, 0]
    target: [-20, 25]
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
