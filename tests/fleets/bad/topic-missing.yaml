# expect: :6:11: robots.hunter_h.pose.topic: required key is missing
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {type: geometry_msgs/msg/PoseStamped}
