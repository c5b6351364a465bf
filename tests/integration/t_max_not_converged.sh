#!/usr/bin/env bash
# A run whose t_max is too short to converge: the coordinator ends it at t_max with DONE
# "t_max reached without convergence at t = T_MAX s" and exits 1; the agents obey DONE (exit
# 0); the recorder writes its files, summary.json saying converged false and stop_reason
# "t_max", and exits 1. Lock-step: the trace still equals `mocam simulate` of the same scenario
# (which does not converge either) to 1e-9.
#
#   t_max_not_converged.sh SCENARIO MODE T_MAX [coordinator options...]
#
# The scenario is SCENARIO with its integration t_max replaced by T_MAX (s).
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
scenario=$1; mode=$2; t_max=$3; shift 3

short=$WORK/short.yaml
sed "s/^  t_max: .*/  t_max: $t_max/" "$scenario" >"$short"
grep -qx "  t_max: $t_max" "$short" || fail "$scenario has no '  t_max:' line to replace"
# The premise: the scenario converges, but not by T_MAX (mocam simulate says so).
"$MOCAM" simulate "$scenario" --out "$WORK/sim_full" --no-plot --quiet >/dev/null ||
  fail "$scenario does not converge in mocam simulate"
set +e
"$MOCAM" simulate "$short" --out "$WORK/sim" --no-plot --quiet >/dev/null
sim_status=$?
set -e
((sim_status == 1)) ||
  fail "mocam simulate of the t_max $t_max s scenario exited $sim_status, not 1"

start coordinator "$MOCAM" coordinator "$short" --mode "$mode" "$@"
start recorder "$MOCAM" recorder --out "$WORK/run" --no-plot
for id in $(robot_ids "$short"); do start "agent_$id" "$MOCAM" agent --id "$id"; done

wait_for_team "$short" 120  # each agent exits 0: DONE ends an agent with 0
for id in $(robot_ids "$short"); do
  grep -q "run done: t_max reached without convergence" "$WORK/agent_$id.log" ||
    fail "agent $id did not log the coordinator's DONE"
done
grep "done:" "$WORK/coordinator.log" || fail "the coordinator did not end the run with DONE"
((coordinator_status == 1)) || fail "the coordinator exited with $coordinator_status, not 1"
grep -qE "done: t_max reached without convergence at t = $t_max s" "$WORK/coordinator.log" ||
  fail "the coordinator's reason is not t_max at t = $t_max s"
((recorder_status == 1)) || fail "the recorder exited with $recorder_status, not 1"
summary=$WORK/run/summary.json
[[ -s $WORK/run/trace.csv ]] || fail "the recorder wrote no trace.csv"
grep -E '"(converged|stop_reason|t_end|final_L)"' "$summary" || fail "no summary.json"
grep -q '"converged": false' "$summary" || fail "summary: not converged false"
grep -q '"stop_reason": "t_max"' "$summary" || fail "summary: stop_reason is not t_max"
grep -qE "\"t_end\": $t_max(\\.0)?," "$summary" || fail "summary: t_end is not $t_max"
if [[ $mode == lockstep ]]; then
  "$MOCAM_TRACE_COMPARE" "$WORK/run/trace.csv" "$WORK/sim/trace.csv" --tolerance 1e-9 ||
    fail "the trace differs from mocam simulate"
fi
echo "PASS"
