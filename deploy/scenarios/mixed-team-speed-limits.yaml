# A mixed team: holonomic and differential-drive (unicycle) robots among both the shadowees and
# the shadowers, every robot with a speed limit that binds while it is far from its goal.
version: 1
name: mixed-team-speed-limits
description: >-
  Multi-robot scenario of our own (not in the paper) on an 8 m x 8 m floor, with the speed limits of
  docs/MATH.md E and the unicycles of docs/MATH.md F. prey_a (holonomic, at most 0.6 m/s) runs
  from (4, 0) to (2, 6), chased by hunter_a1 (unicycle, l = 0.1 m, v <= 0.8 m/s,
  omega <= 2.5 rad/s, focal point (0, -2)) and hunter_a2 (holonomic, at most 0.7 m/s true speed,
  focal point (8, -2)); prey_b (unicycle, l = 0.15 m, v <= 0.5 m/s, omega <= 2 rad/s) runs from
  (-4, 1) to (-3, 6), chased by hunter_b (unicycle, l = 0.1 m, v <= 0.6 m/s, omega <= 1.82 rad/s,
  focal point (-6, -2)). One obstacle between the two columns. Every shadower starts on its
  camouflage constraint line (theta and headings omitted: the bearing, and the direction of each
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
    max_speed: 0.6
  - id: prey_b
    position: [-4, 1]
    target: [-3, 6]
    kinematics: unicycle
    look_ahead: 0.15
    safety_radius: 0.3
    max_speed: 0.5
    max_turn_rate: 2

shadowers:
  - id: hunter_a1
    focal_point: [0, -2]
    chases: prey_a
    r: 2
    kinematics: unicycle
    look_ahead: 0.1
    safety_radius: 0.25
    max_speed: 0.8
    max_turn_rate: 2.5
  - id: hunter_a2
    focal_point: [8, -2]
    chases: prey_a
    r: 2
    max_speed: 0.7
  - id: hunter_b
    focal_point: [-6, -2]
    chases: prey_b
    r: 1.6
    kinematics: unicycle
    look_ahead: 0.1
    safety_radius: 0.25
    max_speed: 0.6
    max_turn_rate: 1.82

obstacles:
  - id: rock
    center: [0, 4]
    radius: 0.3
