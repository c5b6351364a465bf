# expect: :5:72: robots.hunter_h.command.frame = base_link: must be one of: body, world
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: base_link}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
