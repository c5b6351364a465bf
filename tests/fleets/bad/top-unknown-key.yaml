# expect: :2:1: robot: unknown key; allowed keys here: coordinator, recorder, discovery_server, robots
robot:
  hunter: {}
