# expect: :7:63: robots.prey_a.simulated.path.width = 3: not a key of a circle path; its keys: shape, center, radius, speed
robots:
  prey_a:
    plant: observed
    pose: {topic: /p/pose, type: geometry_msgs/msg/PoseStamped}
    simulated:
      path: {shape: circle, center: [0, 0], radius: 1, width: 3}
