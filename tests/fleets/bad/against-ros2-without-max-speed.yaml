# expect: :5:12: robots.hunter_free.plant = ros2: the commands sent to a robot must be bounded: shadowers[2] 'hunter_free' has no max_speed in the scenario SCENARIO (set shadowers[2].max_speed or defaults.max_speed)
# scenario: tests/fleets/scenarios/realtime-mixed.yaml
robots:
  hunter_free:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
