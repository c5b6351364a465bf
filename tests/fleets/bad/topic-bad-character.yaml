# expect: :5:22: robots.hunter_h.command.topic = /tb3-1/cmd_vel: may hold only the characters A-Z, a-z, 0-9, '_' and '/'
robots:
  hunter_h:
    plant: ros2
    command: {topic: /tb3-1/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
