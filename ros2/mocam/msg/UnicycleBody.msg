# The body of a differential-drive robot (docs/MATH.md F); read only when the robot's
# kinematics is KINEMATICS_UNICYCLE.

float64 look_ahead        # l > 0, m: the control point z = (x, y) + l e(psi)
bool has_max_turn_rate    # false: no turn-rate limit (max_turn_rate is then ignored)
float64 max_turn_rate     # omega_max > 0, rad/s
bool has_heading          # false: psi(0) from the robot's first input (heading ignored)
float64 heading           # psi(0), rad, world, counter-clockwise from the world x axis
