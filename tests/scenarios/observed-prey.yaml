# Test scenario (tests/integration/observed_run.sh): a prey mocam does not command (a fleet's
# `plant: observed`, tests/scenarios/observed-prey-*.fleet.yaml) moving on a prescribed path at
# 0.3 m/s, chased from the focal point (0, 0) by a simulated hunter that keeps to its camouflage
# constraint line while it closes in. Real time at time scale 1 (an observed robot moves on the
# wall clock). The prey's target plays no part: an observed shadowee need not arrive, so the run
# converges on capture alone (docs/MATH.md D).
version: 1
name: observed-prey
eta: 1.0
capture_radius: 0.3

defaults:
  gains: {alpha: 1, beta: 1, gamma: 0.1, delta: [2, 2]}
  safety_radius: 0
  target_radius: 0.5

run:
  mode: realtime
  control_rate_hz: 50
  time_scale: 1
  stale_timeout_ms: 500

integration:
  method: rk4
  step: 0.01
  t_max: 60
  record_interval: 0.1

shadowees:
  - id: prey
    position: [0, 6]
    target: [10, 10]

shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 1
    max_speed: 0.6
