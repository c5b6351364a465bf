# expect stalled: left, right, hunter
# Two shadowees swap places head on along y = 0, one shadower chasing the left one from a focal
# point on the same line. The pair term pushes them apart along the line only, and every
# position stays on y = 0 exactly in floating point, so they stop facing each other where the
# pair term balances their attractions: a saddle of L they never leave (docs/MATH.md I).
version: 1
name: head-on-swap
eta: 1.0
capture_radius: 0.5
defaults:
  gains: {alpha: 1, beta: 1, gamma: 0.1, delta: [10, 10]}
  safety_radius: 0.5
  target_radius: 0.5
integration: {method: rk4, step: 0.01, t_max: 200, record_interval: 0.1}
shadowees:
  - {id: left, position: [-10, 0], target: [10, 0]}
  - {id: right, position: [10, 0], target: [-10, 0]}
shadowers:
  - {id: hunter, focal_point: [-30, 0], chases: left, r: 10}
