# expect: :6:79: robots.hunter_h.command.frame = body: a body-frame command (forward speed and turn rate) is for a differential drive; shadowers[1] 'hunter_h' is holonomic in the scenario SCENARIO (use frame: world, or kinematics: unicycle there)
# scenario: tests/fleets/scenarios/realtime-mixed.yaml
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/TwistStamped, frame: body}
    pose: {topic: /a/odom, type: nav_msgs/msg/Odometry, frame_id: odom}
