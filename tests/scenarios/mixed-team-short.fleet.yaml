# Two ROS 2 robots of different interfaces in tests/scenarios/mixed-team-short.yaml: hunter_a1 a
# differential drive (TwistStamped body-frame commands, Odometry in an odom frame placed at
# [0.3, -1.2, 0.4]), hunter_a2 a holonomic base (world-frame Twist, PoseStamped in a "map" frame
# turned a quarter turn about (1, -1)); prey_a, prey_b and hunter_b simulated inside their agents.
# Each robot's odom/map frame is arbitrary here: the simulated robot places its pose by the same
# origin as its agent reads it (a real robot's origin is where its frame lies, docs/ROBOTS.md).
# scenario: tests/scenarios/mixed-team-short.yaml
# Hosts are read by deploy/netns/run_across.sh --fleet only (netns.fleet_mixed_team_two_ros2).
coordinator: {host: h1}
recorder: {host: h1}
robots:
  prey_a: {host: h2}
  prey_b: {host: h2}
  hunter_b: {host: h2}
  hunter_a1:
    plant: ros2
    host: h3
    command: {topic: /tb3_2/cmd_vel, type: geometry_msgs/msg/TwistStamped, frame: body}
    pose: {topic: /tb3_2/odom, type: nav_msgs/msg/Odometry, frame_id: odom, origin: [0.3, -1.2, 0.4]}
    simulated: {rate_hz: 30, max_acceleration: 2.5, max_angular_acceleration: 3.2, position_noise: 0.001, heading_noise: 0.002, seed: 2}
  hunter_a2:
    plant: ros2
    host: h4
    command: {topic: /omni_1/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /mocap/omni_1/pose, type: geometry_msgs/msg/PoseStamped, frame_id: map, origin: [1, -1, 1.5707963267948966]}
    simulated: {rate_hz: 100, max_acceleration: 1.5, position_noise: 0.0005, seed: 3}
