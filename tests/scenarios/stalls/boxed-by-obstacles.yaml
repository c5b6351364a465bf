# expect stalled: prey
# A shadowee in a cup of five obstacles that opens away from its target: the obstacle terms
# push it back out of the cup and its attraction pulls it in, and it settles at a local minimum
# of L (L ≈ 277) it never leaves. Its shadower captures it there (docs/MATH.md I).
version: 1
name: boxed-by-obstacles
eta: 1.0
capture_radius: 0.5
defaults:
  gains: {alpha: 1, beta: 1, gamma: 0.1, delta: [10, 10]}
  safety_radius: 0
  target_radius: 0.5
integration: {method: rk4, step: 0.01, t_max: 200, record_interval: 0.1}
shadowees:
  - {id: prey, position: [3, 0.2], target: [20, 0]}
shadowers:
  - {id: hunter, focal_point: [-10, 0.5], chases: prey, r: 5}
obstacles:
  - {id: front, center: [6, 0], radius: 1.2}
  - {id: upper, center: [5.2, 2.3], radius: 1.2}
  - {id: lower, center: [5.2, -2.3], radius: 1.2}
  - {id: upper_back, center: [3.2, 3.4], radius: 1.2}
  - {id: lower_back, center: [3.2, -3.4], radius: 1.2}
