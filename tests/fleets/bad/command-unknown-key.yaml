# expect: :5:79: robots.hunter_h.command.qos: unknown key; allowed keys here: topic, type, frame, frame_id
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world, qos: reliable}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
