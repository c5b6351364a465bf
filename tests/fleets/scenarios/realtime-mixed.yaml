# The scenario the fleet catalogue (tests/fleets) is checked against: real time at time scale 1,
# holonomic and unicycle robots with and without speed and turn-rate limits.
version: 1
name: fleet-checks-realtime-mixed
capture_radius: 0.1
defaults:
  gains: {alpha: 1, beta: 1, gamma: 0.1, delta: 10}
  safety_radius: 0.2
  target_radius: 0.1
run:
  mode: realtime
  control_rate_hz: 20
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
  - id: hunter_u
    focal_point: [0, -2]
    chases: prey_a
    r: 2
    kinematics: unicycle
    look_ahead: 0.1
    safety_radius: 0.25
    max_speed: 0.3
    max_turn_rate: 2.5
  - id: hunter_h
    focal_point: [8, -2]
    chases: prey_a
    r: 2
    max_speed: 0.25
  - id: hunter_free
    focal_point: [-6, -2]
    chases: prey_b
    r: 1.6
  - id: hunter_u_free_turn
    focal_point: [-10, -4]
    chases: prey_b
    r: 2
    kinematics: unicycle
    look_ahead: 0.1
    safety_radius: 0.25
    max_speed: 0.2
