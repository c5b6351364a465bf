# expect: :5:12: robots.hunter_u_free_turn.plant = ros2: the commands sent to a robot must be bounded: the unicycle shadowers[3] 'hunter_u_free_turn' has no max_turn_rate in the scenario SCENARIO (set shadowers[3].max_turn_rate or defaults.max_turn_rate)
# scenario: tests/fleets/scenarios/realtime-mixed.yaml
robots:
  hunter_u_free_turn:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/TwistStamped, frame: body}
    pose: {topic: /a/odom, type: nav_msgs/msg/Odometry, frame_id: odom}
