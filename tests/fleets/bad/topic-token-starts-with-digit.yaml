# expect: :6:19: robots.hunter_h.pose.topic = /tb3/1pose: a token (between '/') must not start with a digit
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /tb3/1pose, type: geometry_msgs/msg/PoseStamped}
