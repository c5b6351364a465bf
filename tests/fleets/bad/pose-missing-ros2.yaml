# expect: :4:5: robots.hunter.pose: required key is missing for a ros2 robot: its pose source {topic, type}
robots:
  hunter:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
