# expect: :3:3: robots.1hunter: a robot id must match [A-Za-z][A-Za-z0-9_]* and be at most 63 characters
robots:
  1hunter: {}
