# expect: :7:33: robots.hunter_h.simulated.cmd_timeout_ms = 0.5: must be a whole number of ms, 1..600000
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
    simulated: {cmd_timeout_ms: 0.5}
