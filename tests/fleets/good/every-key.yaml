# Every key of the fleet format once (tests/unit/fleet_loader_test.cc checks the structs).
# scenario: tests/fleets/scenarios/realtime-mixed.yaml
coordinator: {host: h1}
recorder: {host: h2}
discovery_server: {host: h64}
robots:
  hunter_u:
    plant: ros2
    host: h3
    command: {topic: /tb3_1/cmd_vel, type: geometry_msgs/msg/TwistStamped, frame: body, frame_id: base_footprint}
    pose: {topic: /tb3_1/odom, type: nav_msgs/msg/Odometry, frame_id: odom, origin: [0.5, -2, 1.5707963267948966]}
    simulated:
      rate_hz: 30
      max_acceleration: 0.5
      max_angular_acceleration: 3.2
      position_noise: 0.01
      heading_noise: 0.02
      cmd_timeout_ms: 250
      seed: 4294967295
  hunter_h:
    plant: ros2
    command: {topic: /omni/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /omni/pose, type: geometry_msgs/msg/PoseStamped, frame_id: map}
  prey_a:
    plant: observed
    pose: {topic: /walker/pose, type: geometry_msgs/msg/PoseStamped}
    simulated:
      path: {shape: circle, center: [3, 1], radius: 1.5, speed: 0.1}
  prey_b:
    plant: observed
    host: h4
    pose: {topic: /mower/odom, type: nav_msgs/msg/Odometry, frame_id: odom}
    simulated:
      path: {shape: lawn_mower, width: 3, spacing: 0.5}
  hunter_free:
    host: h5
