# Two ROS 2 robots of different interfaces in the five-robot mixed team: hunter_a1 a differential
# drive (TwistStamped body-frame commands, wheel odometry), hunter_a2 a holonomic base
# (world-frame Twist, a motion-capture PoseStamped in the scenario's own frame). prey_a, prey_b and
# hunter_b stay simulated inside their agents. docs/ROBOTS.md.
# scenario: deploy/scenarios/mixed-team-speed-limits-realtime.yaml
#
#   mocam run deploy/scenarios/mixed-team-speed-limits-realtime.yaml \
#     --fleet deploy/fleets/mixed-team-speed-limits.fleet.yaml --out out/ [--simulate-robots]
#
# Hosts are read by deploy/netns/run_across.sh --fleet only; mocam run starts everything here.
coordinator: {host: h1}
recorder: {host: h1}
robots:
  prey_a: {host: h2}
  prey_b: {host: h2}
  hunter_a1:
    plant: ros2
    host: h3
    command: {topic: /tb3_2/cmd_vel, type: geometry_msgs/msg/TwistStamped, frame: body}
    # Odometry starts where the robot was switched on: its axle 0.1 m behind its start control
    # point (1.7889, -1.1056), facing along the bearing 0.4636 rad of prey_a from its focal point.
    pose: {topic: /tb3_2/odom, type: nav_msgs/msg/Odometry, frame_id: odom, origin: [1.6994, -1.1503, 0.4636]}
    simulated: {rate_hz: 30, max_acceleration: 2.5, max_angular_acceleration: 3.2, seed: 2}
  hunter_a2:
    plant: ros2
    host: h4
    command: {topic: /omni_1/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /mocap/omni_1/pose, type: geometry_msgs/msg/PoseStamped, frame_id: world}
    simulated: {rate_hz: 100, max_acceleration: 1.5, position_noise: 0.0005, seed: 3}
  hunter_b: {host: h5}
