#!/usr/bin/env bash
# A run that gets stuck (docs/MATH.md I): a scenario of the stall catalogue. The coordinator ends
# it with DONE "stalled at t = … (since …), L = …; not done: …" and exits 1; the agents obey DONE;
# the recorder writes summary.json with converged false, stop_reason "stalled" and a `stall`
# naming the robots the scenario's first line expects ("# expect stalled: a, b"), and exits 1.
# Lock-step: the trace equals `mocam simulate` of the same file, which stalls at the same step.
#
#   stalled_run.sh SCENARIO MODE [coordinator options...]
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
scenario=$1; mode=$2; shift 2

expected=$(sed -n '1s/^# expect stalled: *//p' "$scenario")
[[ -n $expected ]] || fail "$scenario has no '# expect stalled: ...' first line"
set +e
"$MOCAM" simulate "$scenario" --out "$WORK/sim" --no-plot --quiet >/dev/null
sim_status=$?
set -e
((sim_status == 1)) || fail "mocam simulate exited $sim_status, not 1"
stalled_ids() {  # summary.json -> "a, b"
  python3 -c 'import json,sys; s=json.load(open(sys.argv[1]))["stall"]; print(", ".join(r["id"] for r in s["robots"]) if s else "")' "$1"
}
[[ $(stalled_ids "$WORK/sim/summary.json") == "$expected" ]] ||
  fail "mocam simulate: stalled robots '$(stalled_ids "$WORK/sim/summary.json")', not '$expected'"

start coordinator "$MOCAM" coordinator "$scenario" --mode "$mode" "$@"
start recorder "$MOCAM" recorder --out "$WORK/run" --no-plot
for id in $(robot_ids "$scenario"); do start "agent_$id" "$MOCAM" agent --id "$id"; done

wait_for_team "$scenario" 180  # each agent exits 0: DONE ends an agent with 0
grep "done:" "$WORK/coordinator.log" || fail "the coordinator did not end the run with DONE"
((coordinator_status == 1)) || fail "the coordinator exited with $coordinator_status, not 1"
grep -qE "done: stalled at t = [0-9.]+ s \(since t = [0-9.]+ s\), L = [0-9.]+; not done: " \
  "$WORK/coordinator.log" || fail "the coordinator's reason is not a stall"
for id in $(robot_ids "$scenario"); do
  grep -q "run done: stalled at t = " "$WORK/agent_$id.log" ||
    fail "agent $id did not log the coordinator's DONE"
done
((recorder_status == 1)) || fail "the recorder exited with $recorder_status, not 1"
summary=$WORK/run/summary.json
grep -E '"(converged|stop_reason|t_end|final_L)"' "$summary" || fail "no summary.json"
grep -q '"converged": false' "$summary" || fail "summary: not converged false"
grep -q '"stop_reason": "stalled"' "$summary" || fail "summary: stop_reason is not stalled"
[[ $(stalled_ids "$summary") == "$expected" ]] ||
  fail "summary: stalled robots '$(stalled_ids "$summary")', not '$expected'"
if [[ $mode == lockstep ]]; then
  "$MOCAM_TRACE_COMPARE" "$WORK/run/trace.csv" "$WORK/sim/trace.csv" --tolerance 0 ||
    fail "the trace differs from mocam simulate"
fi
echo "PASS"
