# expect: :7:26: robots.hunter_h.simulated.rate_hz = 5000: must be <= 1000 Hz
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
    simulated: {rate_hz: 5000}
