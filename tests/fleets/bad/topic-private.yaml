# expect: :5:22: robots.hunter_h.command.topic = ~/cmd_vel: must be an absolute ROS 2 name starting with '/' (e.g. /tb3_1/cmd_vel); relative and '~' names are not resolved
robots:
  hunter_h:
    plant: ros2
    command: {topic: ~/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
