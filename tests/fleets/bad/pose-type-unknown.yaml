# expect: :6:34: robots.hunter_h.pose.type = geometry_msgs/msg/PoseWithCovarianceStamped: must be one of: geometry_msgs/msg/PoseStamped, nav_msgs/msg/Odometry (the full ROS 2 type name pkg/msg/Type)
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseWithCovarianceStamped}
