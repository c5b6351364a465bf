# deploy/scenarios/mixed-team-speed-limits.yaml in real time at the wall clock's pace, so that
# some of its robots can be ROS 2 robots (deploy/fleets/mixed-team-speed-limits.fleet.yaml,
# docs/ROBOTS.md).
version: 1
name: mixed-team-speed-limits-realtime
description: >-
  deploy/scenarios/mixed-team-speed-limits.yaml (five robots on an 8 m x 8 m floor: prey_a
  holonomic, prey_b, hunter_a1 and hunter_b unicycles, hunter_a2 holonomic, every robot with a
  speed limit and every unicycle with a turn-rate limit) run in real time at time scale 1, every
  agent at 50 Hz, so that any of its robots can be a real or simulated ROS 2 robot whose commands
  are bounded by its limits. Geometry, gains and limits are those of the lock-step file.
eta: 1.0
capture_radius: 0.1

defaults:
  gains: {alpha: 1, beta: 1, gamma: 0.1, delta: 10}
  safety_radius: 0.2
  target_radius: 0.1

# A robot on ROS 2 moves in wall-clock time: real time, time scale 1.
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
