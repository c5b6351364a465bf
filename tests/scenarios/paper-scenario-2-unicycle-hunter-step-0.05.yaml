# deploy/scenarios/paper-scenario-2-unicycle-hunter.yaml with RK4 step h = 0.05 s instead of 0.01 s
# (a fifth of the lock-step steps): the third scenario with the robot ids prey and hunter in the
# teams test (tests/integration/teams_one_domain.sh), whose hunter is a differential drive.
# The paper's Section VII scenario 2 with the hunter a differential-drive robot (docs/MATH.md F),
# its geometry scaled 1:5 so that a TurtleBot3-class robot at its real limits can play it.
version: 1
name: paper-scenario-2-unicycle-hunter-step-0.05
description: >-
  Paper Section VII scenario 2 (deploy/scenarios/paper-scenario-2.yaml) with the hunter a
  unicycle: a TurtleBot3 Waffle-class differential drive, look-ahead l = 0.1 m, forward speed
  limit 0.26 m/s, turn-rate limit 1.82 rad/s (the robot's specified maxima). The paper's 25 m
  workspace is scaled 1:5 to a 5 m lab arena: at 25 m the unlimited law moves the hunter at up
  to 2 m/s (near t = 6 s), far beyond such a robot; at 1:5 it asks for up to 0.8 m/s and
  3.3 rad/s only in the first second, so the limits bind at the start and then release. Shadowee p(0) = (0, 5), target (5, 1), focal point (0, 0),
  r(0) = 2, obstacle centre (2, 3.4) radius 0.4; target and capture radii 0.1 m (the 0.5 m of
  paper-scenario-2 scaled). Gains as in the paper (alpha = 1, beta = 1, gamma = 0.1, delta = 10).
  The hunter starts facing the +x axis (heading 0), square to the arena rather than along its
  first input, so it must turn first: its turn rate and then its forward speed run at their limits
  within the first second. Its safety radius 0.25 m covers its look-ahead plus a 0.15 m body.
  The shadowee stays a point with no limit of its own; it is slowed only as far as the hunter's
  limits require for the tangential motion it forces on it (docs/MATH.md E). The attraction terms
  of L scale with the geometry, the obstacle and singularity ratios do not, so the paths are
  close to, not equal to, the paper's Fig. 5.
eta: 1.0
capture_radius: 0.1

defaults:
  gains: {alpha: 1, beta: 1, gamma: 0.1, delta: [10, 10]}
  safety_radius: 0
  target_radius: 0.1

integration:
  method: rk4
  step: 0.05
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
