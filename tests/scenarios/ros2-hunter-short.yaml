# Test scenario (tests/integration): deploy/scenarios/paper-scenario-2-unicycle-hunter-realtime.yaml
# (real time at time scale 1, the hunter a TurtleBot3-class differential drive) with the prey's
# target moved to (2.5, 4) and the prey's speed bounded, so that a run with ROS 2 robots behind
# `mocam robot` converges in about 20 s of wall clock.
version: 1
name: ros2-hunter-short
description: >-
  deploy/scenarios/paper-scenario-2-unicycle-hunter-realtime.yaml with the prey's target at
  (2.5, 4) (as tests/scenarios/unicycles-binding-limits.yaml) and its speed at most 0.3 m/s, so
  that either robot can be a ROS 2 robot (a ros2 robot needs a max_speed) and the run converges
  in about 20 s at time scale 1. Hunter: look-ahead 0.1 m, v <= 0.26 m/s, omega <= 1.82 rad/s,
  facing +x.
eta: 1.0
capture_radius: 0.1

defaults:
  gains: {alpha: 1, beta: 1, gamma: 0.1, delta: [10, 10]}
  safety_radius: 0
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
  - id: prey
    position: [0, 5]
    target: [2.5, 4]
    max_speed: 0.3

shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 2
    kinematics: unicycle
    look_ahead: 0.1
    safety_radius: 0.25
    max_speed: 0.26
    max_turn_rate: 1.82
    heading: 0   # facing +x; omitted, it would face its first input

obstacles:
  - id: rock
    center: [2, 3.4]
    radius: 0.4
