# expect: :5:12: robots.hunter.plant = ros2: a run with a ros2 or observed robot runs in real time: run.mode of the scenario SCENARIO is lockstep (set run.mode: realtime)
# scenario: deploy/scenarios/paper-scenario-2-unicycle-hunter.yaml
robots:
  hunter:
    plant: ros2
    command: {topic: /tb3_1/cmd_vel, type: geometry_msgs/msg/TwistStamped, frame: body}
    pose: {topic: /tb3_1/odom, type: nav_msgs/msg/Odometry, frame_id: odom}
