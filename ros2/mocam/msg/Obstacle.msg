# A fixed disk obstacle of a Scenario.

string<=64 id    # obstacle id
Vec2 center      # o_l, m, world
float64 radius   # ro_l >= 0, m
