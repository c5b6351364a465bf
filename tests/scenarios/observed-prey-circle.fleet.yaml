# tests/scenarios/observed-prey.yaml with its prey observed, driven by `mocam robot` on a circle
# of radius 2 through its start (0, 6), at 0.3 m/s, counter-clockwise.
# scenario: tests/scenarios/observed-prey.yaml
robots:
  prey:
    plant: observed
    pose: {topic: /prey/pose, type: geometry_msgs/msg/PoseStamped, frame_id: world}
    simulated:
      rate_hz: 50
      path: {shape: circle, center: [2, 6], radius: 2, speed: 0.3}
