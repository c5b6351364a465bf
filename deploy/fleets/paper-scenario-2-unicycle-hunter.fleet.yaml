# The hunter of paper scenario 2 as a ROS 2 differential drive (a TurtleBot3 under the namespace
# tb3_1): mocam sends it TwistStamped body-frame commands (linear.x, angular.z) and reads its
# wheel odometry. The prey stays simulated inside its agent. docs/ROBOTS.md.
# scenario: deploy/scenarios/paper-scenario-2-unicycle-hunter-realtime.yaml
#
#   mocam run deploy/scenarios/paper-scenario-2-unicycle-hunter-realtime.yaml \
#     --fleet deploy/fleets/paper-scenario-2-unicycle-hunter.fleet.yaml --out out/ [--simulate-robots]
#
# Hosts are read by deploy/netns/run_across.sh --fleet only; mocam run starts everything here.
coordinator: {host: h1}
recorder: {host: h1}
robots:
  prey:
    host: h2
  hunter:
    plant: ros2
    host: h3
    command: {topic: /tb3_1/cmd_vel, type: geometry_msgs/msg/TwistStamped, frame: body, frame_id: base_link}
    # Odometry starts where the robot was switched on: its axle at (-0.1, 2) facing +x, i.e. its
    # control point 0.1 m ahead on the hunter's start (0, 2) with the scenario's heading 0.
    pose: {topic: /tb3_1/odom, type: nav_msgs/msg/Odometry, frame_id: odom, origin: [-0.1, 2, 0]}
    # What mocam run --simulate-robots starts in its place (mocam robot --id hunter).
    simulated:
      rate_hz: 30
      max_acceleration: 2.5
      max_angular_acceleration: 3.2
      position_noise: 0.001
      heading_noise: 0.002
      cmd_timeout_ms: 500
      seed: 1
