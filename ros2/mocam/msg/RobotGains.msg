# Gains of one robot's terms of L (docs/MATH.md B). Pure numbers unless stated.

float64 alpha    # alpha > 0: weight of the robot's own attraction G
float64 beta     # beta >= 0: weight of every obstacle term beta G / W
float64 gamma    # gamma > 0: weight of the singularity term gamma V/S (shadowers only)
float64 delta_x  # delta > 0: convergence parameter of (6) for the world x component of u
float64 delta_y  # delta > 0: convergence parameter of (6) for the world y component of u
