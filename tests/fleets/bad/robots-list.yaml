# expect: :2:9: robots = [hunter, prey]: must be a map of robot id to its embodiment (use {} for none), not a list
robots: [hunter, prey]
