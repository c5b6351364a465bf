# The defaults: a ros2 robot with only the required keys, a sim robot without any key.
# scenario: tests/fleets/scenarios/realtime-mixed.yaml
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/TwistStamped, frame: world}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
  hunter_u: {plant: sim}
  hunter_free: {}
