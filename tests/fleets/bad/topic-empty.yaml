# expect: :5:22: robots.hunter_h.command.topic: must not be empty
robots:
  hunter_h:
    plant: ros2
    command: {topic: '', type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
