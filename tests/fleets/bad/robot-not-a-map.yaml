# expect: :3:11: robots.hunter = ros2: must be a map (a robot's embodiment), not a scalar; allowed keys: plant, host, command, pose, simulated
robots:
  hunter: ros2
