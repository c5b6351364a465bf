# expect: :6:77: robots.hunter_h.pose.origin[1] = "2": must be a number, not a quoted string
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped, origin: [1, '2', 0]}
