# The paper's scenario 1 (deploy/scenarios/paper-scenario-1.yaml) with RK4 step h = 0.05 s instead
# of 0.01 s, a fifth of the lock-step steps: with paper-scenario-2-step-0.05.yaml (the same robot
# ids prey and hunter) the short runs of the teams test (tests/integration/teams_one_domain.sh).
# Section VII, Scenario 1 of the paper (seed 000_6687cca85c1caf1b): one shadower, one shadowee,
# no obstacles. State x(0) = (x, y, r, theta) = (25, 0, 10, 0).
version: 1
name: paper-scenario-1-step-0.05
description: >-
  Paper Section VII scenario 1. From the paper: shadowee p(0) = (25, 0), target centre (20, 25),
  focal point (0, 0), r(0) = 10, theta(0) = 0, delta_j = 10 (j = 1..4), alpha1 = alpha2 = 1,
  gamma = 0.1, no obstacles. Our choices (the paper gives none): target radius 0.5 m, capture
  radius 0.5 m, point robots (safety radius 0), no speed limit, RK4 with h = 0.05 s, t_max = 200 s,
  recorded every 0.1 s; eta is irrelevant (the only pair is a shadower and its own shadowee,
  excluded from the pair terms, docs/MATH.md B).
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
    position: [25, 0]
    target: [20, 25]
    gains: {alpha: 1, delta: [10, 10]}   # alpha2, (delta3, delta4)

shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
    theta: 0
    gains: {alpha: 1, gamma: 0.1, delta: [10, 10]}   # alpha1, gamma, (delta1, delta2)

obstacles: []
