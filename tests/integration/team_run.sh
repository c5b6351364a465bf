#!/usr/bin/env bash
# A run with every robot its own process: coordinator, recorder and one agent per robot,
# started here one by one (as a robot team would on separate machines).
#
#   team_run.sh SCENARIO MODE [coordinator options...]   (MODE from-scenario: its run.mode)
#
# Environment knobs: LATE_AGENT=<id> and LATE_DELAY=<s> start that agent late; ROGUE_TARGET and
# ROGUE_AS run mocam_rogue against the run; EXPECT_EQUAL_TO_SIMULATE=1 compares the trace with
# `mocam simulate` to 1e-9; RT_L_TOLERANCE=<rel> checks L non-increasing within that relative
# tolerance between recorded rows (real time).
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
scenario=$1; mode=$2; shift 2

mode_args=()
[[ $mode != from-scenario ]] && mode_args=(--mode "$mode")  # else the run block decides
start coordinator "$MOCAM" coordinator "$scenario" "${mode_args[@]}" "$@"
start recorder "$MOCAM" recorder --out "$WORK/run"
for id in $(robot_ids "$scenario"); do
  [[ $id == "${LATE_AGENT:-}" ]] && continue
  start "agent_$id" "$MOCAM" agent --id "$id"
done
if [[ -n ${LATE_AGENT:-} ]]; then
  wait_log coordinator "waiting for" 30
  sleep "${LATE_DELAY:-3}"  # the stimulus of this test: an agent that starts seconds late
  grep -q "all ready" "$WORK/coordinator.log" && fail "the run started without $LATE_AGENT"
  start "agent_$LATE_AGENT" "$MOCAM" agent --id "$LATE_AGENT"
fi
if [[ -n ${ROGUE_TARGET:-} ]]; then
  start rogue "$MOCAM_ROGUE" --target "$ROGUE_TARGET" --impersonate "$ROGUE_AS" --seconds 120 \
    --rate 100  # thousands of bad samples per run, without starving 2 cores
fi

wait_for coordinator 300
coordinator_status=$STATUS
wait_for recorder 60
recorder_status=$STATUS
for id in $(robot_ids "$scenario"); do
  wait_for "agent_$id" 30
  ((STATUS == 0)) || fail "agent $id exited with $STATUS"
done
((coordinator_status == 0)) || fail "coordinator exited with $coordinator_status"
((recorder_status == 0)) || fail "recorder exited with $recorder_status"
grep -E "ready check passed|done:" "$WORK/coordinator.log"
grep -q '"converged": true' "$WORK/run/summary.json" || fail "summary: not converged"
for f in trace.csv summary.json scenario.yaml; do
  [[ -s $WORK/run/$f ]] || fail "recorder did not write $f"
done

if [[ ${EXPECT_EQUAL_TO_SIMULATE:-0} == 1 ]]; then
  "$MOCAM" simulate "$scenario" --out "$WORK/sim" --no-plot --quiet >/dev/null
  "$MOCAM_TRACE_COMPARE" "$WORK/run/trace.csv" "$WORK/sim/trace.csv" --tolerance 1e-9 ||
    fail "the distributed trace differs from mocam simulate"
fi
if [[ -n ${RT_L_TOLERANCE:-} ]]; then
  grep -E '"(L_monotone|max_L_increase|max_ccl_deviation|t_end)"' "$WORK/run/summary.json"
  grep -q '"L_monotone": true' "$WORK/run/summary.json" ||
    fail "L rose by more than the tolerance ${RT_L_TOLERANCE} x max(1, L)"
fi
if [[ -n ${ROGUE_TARGET:-} ]]; then
  wait_for rogue 30
  cat "$WORK/rogue.log"
  for id in $(robot_ids "$scenario"); do grep -h "admitted" "$WORK/agent_$id.log" || true; done
  for cause in non_finite wrong_run wrong_role wrong_sender foreign_incarnation; do
    grep -hq "rejected [0-9]* $cause" "$WORK"/agent_*.log ||
      fail "no agent counted rejected $cause samples"
  done
fi
echo "PASS"
