# expect: shadowees[1].target = [21, 25]: targets too close together: at the equilibrium shadowees[0] 'prey' (on (20, 25)) and shadowees[1] 'prey2' (on (21, 25)) are 1 apart, must be > d_A + d_B = 1.2
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
  - id: prey2
    position: [-25, 0]
    target: [21, 25]
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
defaults:
  safety_radius: 0.6
