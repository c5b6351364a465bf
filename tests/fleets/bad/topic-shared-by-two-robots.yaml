# expect: :10:19: robots.hunter_u.pose.topic = /a/pose: already used by robots.hunter_h.pose.topic; every command and pose topic of the fleet must be distinct
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
  hunter_u:
    plant: ros2
    command: {topic: /b/cmd_vel, type: geometry_msgs/msg/TwistStamped, frame: body}
    pose: {topic: /a/pose, type: nav_msgs/msg/Odometry}
