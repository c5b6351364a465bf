# tests/scenarios/observed-prey.yaml with its prey observed, driven by `mocam robot` on a lawn
# mower path from its start (0, 6): lanes 3 m long along x, 1 m apart, at 0.3 m/s; the pose as
# Odometry in an odom frame placed at (0.5, 0.5), turned by 0.3 rad.
# scenario: tests/scenarios/observed-prey.yaml
robots:
  prey:
    plant: observed
    pose: {topic: /walker/odom, type: nav_msgs/msg/Odometry, frame_id: odom, origin: [0.5, 0.5, 0.3]}
    simulated:
      rate_hz: 30
      position_noise: 0.002
      path: {shape: lawn_mower, width: 3, spacing: 1, speed: 0.3}
