# expect: :7:21: robots.prey_a.simulated.path.shape = spiral: must be one of: circle, lawn_mower
robots:
  prey_a:
    plant: observed
    pose: {topic: /p/pose, type: geometry_msgs/msg/PoseStamped}
    simulated:
      path: {shape: spiral, center: [0, 0], radius: 1}
