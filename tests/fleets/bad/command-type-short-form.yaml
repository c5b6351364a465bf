# expect: :5:40: robots.hunter_h.command.type = geometry_msgs/Twist: must be one of: geometry_msgs/msg/Twist, geometry_msgs/msg/TwistStamped (the full ROS 2 type name pkg/msg/Type)
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/Twist, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
