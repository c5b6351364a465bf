# expect: :2:14: coordinator = h1: must be a map (where the coordinator runs), not a scalar; allowed keys: host
coordinator: h1
robots: {}
