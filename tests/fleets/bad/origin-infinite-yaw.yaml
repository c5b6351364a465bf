# expect: :6:80: robots.hunter_h.pose.origin[2] = .inf: must be finite
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped, origin: [1, 2, .inf]}
