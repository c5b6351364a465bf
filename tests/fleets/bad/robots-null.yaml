# expect: :2:1: robots = null: must be a map of robot id to its embodiment (use {} for none), not an empty value
robots:
