# A predator robot of a Scenario.

uint8 KINEMATICS_HOLONOMIC=0  # a point that moves in any direction
uint8 KINEMATICS_UNICYCLE=1   # a differential drive; the law drives its control point

string<=64 id             # robot id, unique among all robots: [A-Za-z][A-Za-z0-9_]*
Vec2 focal_point          # f_j, m, world
string<=64 chases         # id of the shadowee this shadower chases
float64 initial_r         # r_j(0) > 0, m, distance from f_j
float64 initial_theta     # theta_j(0), rad, world (the bearing of the shadowee from f_j)
RobotGains gains          # alpha beta gamma delta_x delta_y of this robot
float64 safety_radius     # d >= 0, m
bool has_max_speed        # false: no speed limit (max_speed is then ignored)
float64 max_speed         # true speed limit, m/s, tangential part included (unicycle: |v|)
uint8 kinematics          # KINEMATICS_*
UnicycleBody unicycle     # read when kinematics is KINEMATICS_UNICYCLE
