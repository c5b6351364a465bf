# expect: :6:16: robots.prey_a.simulated.path: required key is missing for an observed robot: the prescribed path its stand-in drives under mocam run --simulate-robots (shape circle or lawn_mower)
robots:
  prey_a:
    plant: observed
    pose: {topic: /p/pose, type: geometry_msgs/msg/PoseStamped}
    simulated: {rate_hz: 20}
