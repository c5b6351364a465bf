# The paper's scenario 2 (deploy/scenarios/paper-scenario-2.yaml) with RK4 step h = 0.05 s instead
# of 0.01 s: the same run (arrival at t = 81.65 s against 81.63 s) in a fifth of the lock-step
# steps, for the lock-step test under 30 % message loss, where every step pays for repairs.
# Section VII, Scenario 2 of the paper (seed 000_6687cca85c1caf1b): one shadower, one shadowee,
# one fixed obstacle. State x(0) = (x, y, r, theta) = (0, 25, 10, pi/2) (Figure 5).
version: 1
name: paper-scenario-2-step-0.05
description: >-
  Paper Section VII scenario 2. From the paper: shadowee p(0) = (0, 25), target centre (25, 5),
  focal point (0, 0), r(0) = 10, theta(0) = pi/2, obstacle centre (10, 17) radius 2, and as in
  scenario 1 delta_j = 10, alpha1 = alpha2 = 1, gamma = 0.1. The paper gives no beta; docs/MATH.md A
  fixes beta = 1 for every obstacle term (beta_11 = beta_21 = 1). Our choices: target radius 0.5 m,
  capture radius 0.5 m, point robots (safety radius 0), no speed limit, RK4 with h = 0.05 s,
  t_max = 200 s, recorded every 0.1 s; eta is irrelevant (the only pair is a shadower and its own
  shadowee, excluded from the pair terms, docs/MATH.md B).
eta: 1.0
capture_radius: 0.5

defaults:
  gains: {alpha: 1, beta: 1, gamma: 0.1, delta: [10, 10]}
  safety_radius: 0
  target_radius: 0.5

integration:
  method: rk4
  step: 0.05
  t_max: 200
  record_interval: 0.1
  stop_when_converged: true

shadowees:
  - id: prey
    position: [0, 25]
    target: [25, 5]
    gains: {alpha: 1, beta: 1, delta: [10, 10]}   # alpha2, beta_21, (delta3, delta4)

shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
    theta: 1.5707963267948966   # pi/2: the bearing of (0, 25) from (0, 0)
    gains: {alpha: 1, beta: 1, gamma: 0.1, delta: [10, 10]}   # alpha1, beta_11, gamma, (delta1, delta2)

obstacles:
  - id: rock
    center: [10, 17]
    radius: 2
