# expect: :7:13: robots.prey_a.simulated.path.shape: required key is missing
robots:
  prey_a:
    plant: observed
    pose: {topic: /p/pose, type: geometry_msgs/msg/PoseStamped}
    simulated:
      path: {center: [0, 0], radius: 1}
