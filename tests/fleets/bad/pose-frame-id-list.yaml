# expect: :6:75: robots.hunter_h.pose.frame_id = [odom]: must be a string, not a list
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped, frame_id: [odom]}
