# expect: :4:5: robots.hunter.command: required key is missing for a ros2 robot: its velocity command interface {topic, type, frame}
robots:
  hunter:
    plant: ros2
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
