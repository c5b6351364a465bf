# A prey robot of a Scenario.

uint8 KINEMATICS_HOLONOMIC=0  # a point that moves in any direction
uint8 KINEMATICS_UNICYCLE=1   # a differential drive; the law drives its control point

string<=64 id             # robot id, unique among all robots: [A-Za-z][A-Za-z0-9_]*
Vec2 initial_position     # p_k(0), m, world
Vec2 target               # tau_k, centre of the target disk, m, world
float64 target_radius     # r_t, m
RobotGains gains          # alpha beta gamma delta_x delta_y of this robot
float64 safety_radius     # d >= 0, m (0: point mass)
bool has_max_speed        # false: no speed limit (max_speed is then ignored)
float64 max_speed         # true speed limit, m/s (unicycle: forward speed |v|)
uint8 kinematics          # KINEMATICS_*
UnicycleBody unicycle     # read when kinematics is KINEMATICS_UNICYCLE
bool observed             # moved by someone else (fleet `plant: observed`): never commanded
