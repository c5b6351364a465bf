# Test scenario (tests/integration): two differential drives and a holonomic robot whose speed
# limits bind (docs/MATH.md E, F), small enough for a short distributed run.
version: 1
name: unicycles-binding-limits
description: >-
  Paper scenario 2 scaled 1:5 (as deploy/scenarios/paper-scenario-2-unicycle-hunter.yaml), with
  the prey's target moved to (2.5, 4) so that the run converges at t = 20.5 s, and with the prey
  a unicycle too (l = 0.15 m, v <= 0.3 m/s, omega <= 1.5 rad/s, starting faced along
  +y, so it turns first) and a second, holonomic hunter from focal point (5, 6) with a true speed
  limit of 0.2 m/s. Every robot runs at a limit in the first seconds: the hunter (l = 0.1 m,
  v <= 0.26 m/s, omega <= 1.82 rad/s, faced along +x) at its turn rate, the prey at its forward
  speed and held down by its hunters' tangential share. Used by the integration tests for
  lock-step equal to `mocam simulate` to the bit and real time within limits.
eta: 1.0
capture_radius: 0.1

defaults:
  gains: {alpha: 1, beta: 1, gamma: 0.1, delta: [10, 10]}
  safety_radius: 0
  target_radius: 0.1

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
    kinematics: unicycle
    look_ahead: 0.15
    safety_radius: 0.25
    max_speed: 0.3
    max_turn_rate: 1.5
    heading: 1.5707963267948966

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
    heading: 0
  - id: wingman
    focal_point: [5, 6]
    chases: prey
    r: 1.5
    safety_radius: 0.2
    max_speed: 0.2

obstacles:
  - id: rock
    center: [2, 3.4]
    radius: 0.4
