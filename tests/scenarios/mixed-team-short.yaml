# Test scenario (tests/integration): deploy/scenarios/mixed-team-speed-limits-realtime.yaml (five
# robots in real time at time scale 1, every robot with a speed limit and every unicycle with a
# turn-rate limit) at about half its size (positions, focal points and the rock's centre halved,
# the hunters started further out on their lines and the targets nearer; bodies, gains and
# limits unchanged), so that a run with two ROS 2 robots behind `mocam robot`
# (tests/scenarios/mixed-team-short.fleet.yaml) converges at t = 41 s.
version: 1
name: mixed-team-short
description: >-
  deploy/scenarios/mixed-team-speed-limits-realtime.yaml at about half size: prey_a holonomic, prey_b,
  hunter_a1 and hunter_b unicycles, hunter_a2 holonomic; every robot with its speed limit and
  every unicycle with its turn-rate limit as there.
eta: 1.0
capture_radius: 0.1

defaults:
  gains: {alpha: 1, beta: 1, gamma: 0.1, delta: 10}
  safety_radius: 0.2
  target_radius: 0.1

run:
  mode: realtime
  control_rate_hz: 50
  time_scale: 1
  stale_timeout_ms: 500

integration:
  method: rk4
  step: 0.01
  t_max: 200
  record_interval: 0.1
  stop_when_converged: true

shadowees:
  - id: prey_a
    position: [2, 0]
    target: [1.5, 1.5]
    max_speed: 0.25
  - id: prey_b
    position: [-2, 0.5]
    target: [-1.8, 2]
    kinematics: unicycle
    look_ahead: 0.15
    safety_radius: 0.3
    max_speed: 0.2
    max_turn_rate: 1
    heading: 0

shadowers:
  - id: hunter_a1
    focal_point: [0, -1]
    chases: prey_a
    r: 1.6
    kinematics: unicycle
    look_ahead: 0.1
    safety_radius: 0.25
    max_speed: 0.3
    max_turn_rate: 2.5
  - id: hunter_a2
    focal_point: [4, -1]
    chases: prey_a
    r: 1.6
    max_speed: 0.25
  - id: hunter_b
    focal_point: [-3, -1]
    chases: prey_b
    r: 1.3
    kinematics: unicycle
    look_ahead: 0.1
    safety_radius: 0.25
    max_speed: 0.18
    max_turn_rate: 1.82

obstacles:
  - id: rock
    center: [0, 2]
    radius: 0.3
