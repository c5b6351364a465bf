# expect: :6:19: robots.hunter_h.pose.topic = /: must name a topic below '/' (e.g. /tb3_1/cmd_vel)
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /, type: geometry_msgs/msg/PoseStamped}
