# The paper's Section VII scenario 2 with the hunter a differential-drive robot (docs/MATH.md F),
# its geometry scaled 1:10 so that a TurtleBot3-class robot at its real limits can play it.
version: 1
name: paper-scenario-2-unicycle-hunter
description: >-
  Paper Section VII scenario 2 (deploy/scenarios/paper-scenario-2.yaml) with the hunter a
  unicycle: a TurtleBot3 Waffle-class differential drive, look-ahead l = 0.1 m, forward speed
  limit 0.26 m/s, turn-rate limit 1.82 rad/s (the robot's specified maxima). At the paper's 25 m
  such a robot would take minutes, so the geometry is scaled 1:10 to a 2.5 m arena of the kind a
  lab has: shadowee p(0) = (0, 2.5), target (2.5, 0.5), focal point (0, 0), r(0) = 1, obstacle
  centre (1, 1.7) radius 0.2; target and capture radii 0.05 m (the paper-scenario-2 choices of
  0.5 m scaled). Gains as in the paper (alpha = 1, beta = 1, gamma = 0.1, delta = 10). The hunter's
  safety radius 0.25 m covers its look-ahead plus a 0.15 m body; the shadowee stays a point with no
  speed limit of its own, so it is slowed only by the hunter's turn-rate limit on the tangential
  motion it forces (docs/MATH.md E), and both limits bind while the robots are far from their
  goal. The attraction terms of L are quadratic and scale with the geometry, the obstacle and
  singularity ratios do not, so the paths are close to, not equal to, the paper's Fig. 5.
eta: 1.0
capture_radius: 0.05

defaults:
  gains: {alpha: 1, beta: 1, gamma: 0.1, delta: [10, 10]}
  safety_radius: 0
  target_radius: 0.05

integration:
  method: rk4
  step: 0.01
  t_max: 200
  record_interval: 0.1
  stop_when_converged: true

shadowees:
  - id: prey
    position: [0, 2.5]
    target: [2.5, 0.5]

shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 1
    kinematics: unicycle
    look_ahead: 0.1
    safety_radius: 0.25
    max_speed: 0.26
    max_turn_rate: 1.82

obstacles:
  - id: rock
    center: [1, 1.7]
    radius: 0.2
