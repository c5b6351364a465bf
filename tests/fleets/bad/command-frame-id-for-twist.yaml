# expect: :5:89: robots.hunter_h.command.frame_id = world: only a geometry_msgs/msg/TwistStamped has a header.frame_id; a geometry_msgs/msg/Twist has none
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world, frame_id: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
