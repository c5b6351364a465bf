# expect: :3:24: robots.hunter.kinematics: unknown key; allowed keys here: plant, host, command, pose, simulated
robots:
  hunter: {plant: sim, kinematics: unicycle}
