# One shadowee chased by both kinds of shadower (docs/MATH.md G): a bat that keeps the moth at a
# constant absolute bearing (a focal point at infinity) and a hunter with a focal point.
version: 1
name: bat-and-hunter-one-moth
description: >-
  Bat-style pursuit (constant absolute target direction, the focal point at infinity of
  docs/MATH.md G) beside the paper's camouflage against a fixed point, on one shadowee. The moth
  flies from (0, 0) to (20, 25) past a tree at (12, 10). The bat starts 12 m west of it and keeps
  the moth due east (focal_direction [1, 0]) while it closes in; the hunter hides against its
  focal point (30, -10) and starts 10 m from it on the line to the moth. Gains as the paper
  (alpha 1, gamma 0.1 for the hunter, delta 10), beta 1, eta 1, safety radius 0.3 m; the bat is
  limited to 3 m/s, which also slows the moth (docs/MATH.md E, G).
eta: 1.0
capture_radius: 0.5

defaults:
  gains: {alpha: 1, beta: 1, gamma: 0.1, delta: 10}
  safety_radius: 0.3
  target_radius: 0.5

integration:
  method: rk4
  step: 0.01
  t_max: 150
  record_interval: 0.1
  stop_when_converged: true

shadowees:
  - id: moth
    position: [0, 0]
    target: [20, 25]

shadowers:
  - id: bat
    focal_direction: [1, 0]
    chases: moth
    distance: 12
    gains: {alpha: 1, beta: 1, delta: 10}
    max_speed: 3
  - id: hunter
    focal_point: [30, -10]
    chases: moth
    r: 10

obstacles:
  - id: tree
    center: [12, 10]
    radius: 1.5
