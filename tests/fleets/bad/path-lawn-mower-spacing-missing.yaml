# expect: :7:13: robots.prey_a.simulated.path.spacing: required key is missing
robots:
  prey_a:
    plant: observed
    pose: {topic: /p/pose, type: geometry_msgs/msg/PoseStamped}
    simulated:
      path: {shape: lawn_mower, width: 3}
