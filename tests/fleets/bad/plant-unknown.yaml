# expect: :3:19: robots.hunter.plant = gazebo: must be one of: sim, ros2, observed
robots:
  hunter: {plant: gazebo}
