# expect: :6:72: robots.hunter_u.command.frame = world: a world-frame velocity is for a holonomic robot; shadowers[0] 'hunter_u' is a unicycle (kinematics: unicycle) in the scenario SCENARIO (use frame: body)
# scenario: tests/fleets/scenarios/realtime-mixed.yaml
robots:
  hunter_u:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
