# expect: :7:23: robots.hunter_h.simulated.seed = -1: must be a whole number, 0..4294967295
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
    simulated: {seed: -1}
