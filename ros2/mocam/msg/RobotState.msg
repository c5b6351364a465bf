# The state of one robot, published by its own process on /mocam/robot/<robot_id>/state.

uint8 ROLE_SHADOWEE=0   # a prey robot, moving freely
uint8 ROLE_SHADOWER=1   # a predator on the ray from its focal point

# stage 0..3 are the RK4 stages k1..k4 of step n; STAGE_COMMITTED is the state x(t_n) after
# step n was completed (the only value real-time mode uses).
uint8 STAGE_COMMITTED=255

uint8 HEALTH_OK=0             # controller ran on admitted, fresh inputs
uint8 HEALTH_HOLDING_STALE=1  # holding still (zero velocity): a needed input is missing or stale

string<=64 robot_id       # the robot this state is of (must match the topic and sender)
uint8 role                # ROLE_SHADOWEE or ROLE_SHADOWER
uint64 run_id             # Scenario.run_id of the run this state belongs to
uint64 incarnation        # random per process start: a restarted agent gets a new one
uint64 sequence_number    # strictly increasing per incarnation, from 1
uint64 step               # integration step index n (t_n = n h in lock-step)
uint8 stage               # RK4 stage 0..3 of step n, or STAGE_COMMITTED
float64 t                 # scenario time of this state, s
float64 x                 # position, m, world
float64 y                 # position, m, world
float64 vx                # actual velocity, m/s, world
float64 vy                # actual velocity, m/s, world
float64 ux                # control input u of (6) after the speed limit, m/s, world
float64 uy                # control input u of (6) after the speed limit, m/s, world
float64 r                 # shadower: r_j, m, distance from f_j (shadowee: 0)
float64 theta             # shadower: theta_j, rad, world (shadowee: 0)
float64 heading           # unicycle: psi, rad, world (holonomic: 0)
int64 stamp_unix_ns       # wall clock when published, ns since the Unix epoch
uint8 health              # HEALTH_*
string<=128 reason        # short human-readable reason for a non-OK health; else empty
