# Integration settings of a Scenario. Times are scenario time.

uint8 METHOD_RK4=0     # classical fixed-step Runge-Kutta 4
uint8 METHOD_DOPRI5=1  # adaptive Dormand-Prince 5(4)

uint8 method                # METHOD_RK4 or METHOD_DOPRI5
float64 step_s              # fixed step h (RK4) or initial step (DOPRI5), s
float64 t_max_s             # the run ends at t_max at the latest, s
float64 record_interval_s   # spacing of recorded rows, s
float64 abs_tol             # DOPRI5 absolute tolerance, in the units of each state entry
float64 rel_tol             # DOPRI5 relative tolerance, dimensionless
bool stop_when_converged    # end at the first instant all robots arrived/captured
float64 stall_time_s        # a stall lasts this long before it is one, s
float64 stall_speed         # every robot slower than this, m/s
float64 stall_l_rate        # |dL/dt| below this times max(1, L), 1/s
bool stop_when_stalled      # end the run at the first stalled instant
