# expect: :6:19: robots.hunter_h.pose.topic = /a/cmd_vel: already used by robots.hunter_h.command.topic; every command and pose topic of the fleet must be distinct
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /a/cmd_vel, type: geometry_msgs/msg/PoseStamped}
