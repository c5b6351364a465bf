# Real time, but faster than the wall clock: no ROS 2 robot may take part (tests/fleets).
version: 1
name: fleet-checks-time-scale-2
capture_radius: 0.1
defaults:
  target_radius: 0.1
run:
  mode: realtime
  time_scale: 2
shadowees:
  - id: prey
    position: [0, 5]
    target: [5, 1]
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
