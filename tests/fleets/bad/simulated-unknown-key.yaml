# expect: :7:30: robots.hunter_h.simulated.latency_ms: unknown key; allowed keys here: rate_hz, max_acceleration, max_angular_acceleration, position_noise, heading_noise, cmd_timeout_ms, seed, path
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
    simulated: {rate_hz: 50, latency_ms: 3}
