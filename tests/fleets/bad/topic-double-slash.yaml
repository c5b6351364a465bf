# expect: :5:22: robots.hunter_h.command.topic = /a//cmd_vel: must not contain '//' (an empty token)
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a//cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
