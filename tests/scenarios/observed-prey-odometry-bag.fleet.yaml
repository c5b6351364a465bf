# The prey of observed-prey.yaml observed through a recorded robot's odometry that
# `mocam replay` publishes (tests/integration/bag_observed_run.sh, run without
# --simulate-robots, so the simulated block only satisfies the fleet's rules): the bag drives
# the circle of centre (2, 6), radius 2 at 0.3 m/s.
robots:
  prey:
    plant: observed
    pose: {topic: /prey/odom, type: nav_msgs/msg/Odometry, frame_id: world}
    simulated:
      rate_hz: 50
      path: {shape: circle, center: [2, 6], radius: 2, speed: 0.3}
