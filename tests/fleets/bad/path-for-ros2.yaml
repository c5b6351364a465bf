# expect: :8:13: robots.hunter_h.simulated.path = {shape: circle, center: [0, 0], radius: 1}: only an observed robot's stand-in drives a prescribed path; a ros2 robot's stand-in moves as its commands say
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
    simulated:
      path: {shape: circle, center: [0, 0], radius: 1}
