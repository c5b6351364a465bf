# Rejected peer samples by cause, counted since the process started.

uint64 non_finite           # a number was NaN or infinite
uint64 unknown_robot        # robot_id not in the scenario
uint64 wrong_role           # role differs from the scenario's
uint64 wrong_topic          # robot_id differs from the topic it arrived on
uint64 wrong_sender         # published by another process than the robot's own
uint64 unknown_sender       # publishing participant not (yet) discovered
uint64 wrong_run            # run_id differs from the scenario's
uint64 out_of_order         # sequence not increasing within one incarnation
uint64 foreign_incarnation  # a second source for a robot whose first source is alive
