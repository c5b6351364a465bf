# A command of the coordinator to every process, on /mocam/run_control.

uint8 COMMAND_START=0  # begin stepping from t
uint8 COMMAND_STOP=3   # abort the run; processes exit
uint8 COMMAND_DONE=4   # the run finished normally; processes exit

uint64 run_id           # Scenario.run_id this command is for
uint64 sequence_number  # strictly increasing per coordinator, from 1
uint8 command           # COMMAND_*
float64 t               # scenario time the command refers to, s
uint64 step             # lock-step index the command refers to (0 if not applicable)
int64 stamp_unix_ns     # wall clock when the command was issued, ns since the Unix epoch
string<=256 reason      # why (for STOP and DONE), else empty
