# expect: :7:53: robots.prey_a.simulated.path.radius = 0: must be > 0
robots:
  prey_a:
    plant: observed
    pose: {topic: /p/pose, type: geometry_msgs/msg/PoseStamped}
    simulated:
      path: {shape: circle, center: [0, 0], radius: 0}
