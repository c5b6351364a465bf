# expect: :7:13: robots.prey_a.simulated.path.center: required key is missing
robots:
  prey_a:
    plant: observed
    pose: {topic: /p/pose, type: geometry_msgs/msg/PoseStamped}
    simulated:
      path: {shape: circle, radius: 1}
