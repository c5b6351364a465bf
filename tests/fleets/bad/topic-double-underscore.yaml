# expect: :5:22: robots.hunter_h.command.topic = /a/cmd__vel: must not contain '__' (repeated underscores are reserved in ROS 2 names)
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd__vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
