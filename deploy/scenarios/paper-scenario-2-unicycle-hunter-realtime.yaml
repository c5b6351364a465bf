# deploy/scenarios/paper-scenario-2-unicycle-hunter.yaml in real time at the wall clock's pace, so
# that its hunter can be a ROS 2 robot (deploy/fleets/paper-scenario-2-unicycle-hunter.fleet.yaml,
# docs/ROBOTS.md).
version: 1
name: paper-scenario-2-unicycle-hunter-realtime
description: >-
  deploy/scenarios/paper-scenario-2-unicycle-hunter.yaml (the paper's Section VII scenario 2 at
  1:5 with the hunter a TurtleBot3 Waffle-class differential drive: look-ahead 0.1 m, forward
  speed at most 0.26 m/s, turn rate at most 1.82 rad/s) run in real time at time scale 1, every
  agent at 50 Hz, so that the hunter can be a real or simulated ROS 2 robot whose commands are
  bounded by its limits. Geometry, gains and limits are those of the lock-step file.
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
    target: [5, 1]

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
