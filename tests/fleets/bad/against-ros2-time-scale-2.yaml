# expect: :5:12: robots.hunter.plant = ros2: a run with a ros2 or observed robot runs at the wall clock's pace: run.time_scale of the scenario SCENARIO is 2 (it must be 1)
# scenario: tests/fleets/scenarios/realtime-time-scale-2.yaml
robots:
  hunter:
    plant: ros2
    command: {topic: /tb3_1/cmd_vel, type: geometry_msgs/msg/TwistStamped, frame: body}
    pose: {topic: /tb3_1/odom, type: nav_msgs/msg/Odometry, frame_id: odom}
