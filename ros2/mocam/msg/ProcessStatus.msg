# The status of one process, on /mocam/process_status (one writer per process, the latest
# status kept for late joiners).

uint8 PROCESS_COORDINATOR=0
uint8 PROCESS_AGENT=1
uint8 PROCESS_RECORDER=2
uint8 PROCESS_LAUNCHER=3

uint8 PROCESS_JOINED=0   # participant up, scenario not yet received
uint8 PROCESS_READY=1    # scenario received and accepted, endpoints matched
uint8 PROCESS_RUNNING=2
uint8 PROCESS_HOLDING=3
uint8 PROCESS_DONE=4
uint8 PROCESS_FAILED=5   # reason says why

string<=96 process_name   # the participant name, e.g. mocam/agent/<robot_id>
uint8 role                # PROCESS_COORDINATOR .. PROCESS_LAUNCHER
string<=64 robot_id       # the robot of an agent, else empty
uint64 run_id             # run the process takes part in (0 before the scenario)
uint8 state               # PROCESS_JOINED .. PROCESS_FAILED
string<=256 reason        # why (for FAILED, HOLDING), else empty
uint64 step               # last committed step of an agent, else 0
RejectCounters rejected   # cumulative since the process started
int64 stamp_unix_ns       # wall clock when published, ns since the Unix epoch
