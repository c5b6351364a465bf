# expect: :6:73: robots.hunter_h.pose.origin = [1, 2]: must be a list [x, y, yaw] of 3 numbers (m, m, rad): where the pose frame's origin lies in the scenario's world frame
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped, origin: [1, 2]}
