# expect: :5:14: robots.hunter_h.command.type: required key is missing
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
