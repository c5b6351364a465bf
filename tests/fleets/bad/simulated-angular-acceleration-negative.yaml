# expect: :7:43: robots.hunter_h.simulated.max_angular_acceleration = -1: must be > 0
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
    simulated: {max_angular_acceleration: -1}
