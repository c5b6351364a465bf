# expect stalled: a, b, c, h
# Three shadowees crossing symmetrically: on a circle of radius 10 at 120° from each other, each
# with its target diametrically opposite. They meet near the centre, where the pair terms balance
# the attractions (a saddle of L at L ≈ 297): they slow to a standstill, and only rounding breaks
# the symmetry tens of seconds later (docs/MATH.md I). The shadower of a follows it in.
version: 1
name: symmetric-crossing-three
eta: 1.0
capture_radius: 0.5
defaults:
  gains: {alpha: 1, beta: 1, gamma: 0.1, delta: [10, 10]}
  safety_radius: 0.5
  target_radius: 0.5
integration: {method: rk4, step: 0.01, t_max: 200, record_interval: 0.1}
shadowees:
  - {id: a, position: [0, 10], target: [0, -10]}
  - {id: b, position: [-8.660254037844386, -5], target: [8.660254037844386, 5]}
  - {id: c, position: [8.660254037844386, -5], target: [-8.660254037844386, 5]}
shadowers:
  - {id: h, focal_point: [0, 30], chases: a, r: 15}
