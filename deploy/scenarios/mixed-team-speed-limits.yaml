# A mixed team: holonomic and differential-drive (unicycle) robots among both the shadowees and
# the shadowers, every robot with a speed limit that binds for the first seconds of the run.
version: 1
name: mixed-team-speed-limits
description: >-
  Multi-robot scenario of our own (not in the paper) on an 8 m x 8 m floor, with the speed limits
  of docs/MATH.md E and the unicycles of docs/MATH.md F. prey_a (holonomic, at most 0.25 m/s) runs
  from (4, 0) to (2, 6), chased by hunter_a1 (unicycle, l = 0.1 m, v <= 0.3 m/s,
  omega <= 2.5 rad/s, focal point (0, -2)) and hunter_a2 (holonomic, at most 0.25 m/s true speed,
  tangential part included, focal point (8, -2)); prey_b (unicycle, l = 0.15 m, v <= 0.2 m/s,
  omega <= 1 rad/s, starting faced along +x) runs from (-4, 1) to (-3, 6), chased by hunter_b
  (unicycle, l = 0.1 m, v <= 0.18 m/s, omega <= 1.82 rad/s, focal point (-6, -2)). One obstacle
  between the two columns. The law asks every robot for more than its speed limit at the start,
  so each runs at its limit for between 1 and 17 s (prey_b also at its turn-rate limit while it
  turns from +x), then slows below it as it nears its goal. Every shadower starts on its
  camouflage constraint line (theta omitted: the bearing; headings omitted: the direction of the
  robot's first input). Gains as in the paper (alpha = 1, gamma = 0.1, delta = 10), beta = 1,
  eta = 1; safety radii cover each unicycle's look-ahead plus its body.
eta: 1.0
capture_radius: 0.1

defaults:
  gains: {alpha: 1, beta: 1, gamma: 0.1, delta: 10}
  safety_radius: 0.2
  target_radius: 0.1

integration:
  method: rk4
  step: 0.01
  t_max: 200
  record_interval: 0.1
  stop_when_converged: true

shadowees:
  - id: prey_a
    position: [4, 0]
    target: [2, 6]
    max_speed: 0.25
  - id: prey_b
    position: [-4, 1]
    target: [-3, 6]
    kinematics: unicycle
    look_ahead: 0.15
    safety_radius: 0.3
    max_speed: 0.2
    max_turn_rate: 1
    heading: 0

shadowers:
  - id: hunter_a1
    focal_point: [0, -2]
    chases: prey_a
    r: 2
    kinematics: unicycle
    look_ahead: 0.1
    safety_radius: 0.25
    max_speed: 0.3
    max_turn_rate: 2.5
  - id: hunter_a2
    focal_point: [8, -2]
    chases: prey_a
    r: 2
    max_speed: 0.25
  - id: hunter_b
    focal_point: [-6, -2]
    chases: prey_b
    r: 1.6
    kinematics: unicycle
    look_ahead: 0.1
    safety_radius: 0.25
    max_speed: 0.18
    max_turn_rate: 1.82

obstacles:
  - id: rock
    center: [0, 4]
    radius: 0.3
