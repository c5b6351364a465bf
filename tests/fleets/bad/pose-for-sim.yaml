# expect: :5:11: robots.hunter.pose = {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}: only a ros2 or observed robot reads its pose from a topic; a sim robot is simulated inside its agent
robots:
  hunter:
    plant: sim
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
