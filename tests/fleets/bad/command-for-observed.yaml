# expect: :6:14: robots.prey_a.command = {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: wo…: an observed robot is never commanded (mocam only reads its pose); use plant: ros2 for a robot mocam drives
robots:
  prey_a:
    plant: observed
    pose: {topic: /p/pose, type: geometry_msgs/msg/PoseStamped}
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
