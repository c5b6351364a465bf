# Everything a process needs to reconstruct a mocam scenario exactly, plus the run settings.
# Published once per run by the coordinator on /mocam/scenario. Lengths in m, angles in rad
# counter-clockwise from the world x axis, wall-clock stamps in ns since the Unix epoch (UTC).

uint8 MODE_LOCKSTEP=0  # step n + 1 from the states of step n of every robot needed
uint8 MODE_REALTIME=1  # every robot at its own rate on the freshest states it has

# --- run settings
uint64 run_id               # identifies this run; every other message carries it
uint8 mode                  # MODE_LOCKSTEP or MODE_REALTIME
float64 control_rate_hz     # real-time control loop rate, Hz (wall clock)
float64 time_scale          # scenario seconds per wall-clock second (real time), > 0
uint32 stale_timeout_ms     # a peer state older than this (wall clock, ms) is absent input
int64 start_unix_ns         # wall clock when the coordinator published this scenario, ns
                            # (informational; t = 0 is the stamp of RunControl START)
bool recorded               # a recorder takes part (lock-step flow control)

# --- the scenario
int32 version               # scenario file format version
string name                 # scenario name
string description          # free text
string source               # file the coordinator loaded, for messages; may be empty
Shadowee[] shadowees        # robots 0..M-1, in scenario order
Shadower[] shadowers        # robots M..M+N-1, in scenario order
Obstacle[] obstacles        # in scenario order
float64 eta                 # eta >= 0: weight of the inter-robot avoidance terms (pure number)
float64 capture_radius      # epsilon_capture > 0, m
IntegrationSettings integration  # integrator and its step/horizon/tolerances
