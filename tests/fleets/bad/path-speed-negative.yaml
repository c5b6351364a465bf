# expect: :7:62: robots.prey_a.simulated.path.speed = -0.2: must be > 0
robots:
  prey_a:
    plant: observed
    pose: {topic: /p/pose, type: geometry_msgs/msg/PoseStamped}
    simulated:
      path: {shape: lawn_mower, width: 3, spacing: 1, speed: -0.2}
