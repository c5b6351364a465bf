#!/usr/bin/env bash
# A run with every robot its own process: coordinator, recorder and one agent per robot,
# started here one by one (as a robot team would on separate machines).
#
#   team_run.sh SCENARIO MODE [coordinator options...]   (MODE from-scenario: its run.mode)
#
# Environment knobs: REFUSED_DRIVER=<id> first checks that the agent of that unicycle robot
# refuses `--plant driver` (exit 2, the robot named) in a real-time run of the scenario;
# LATE_AGENT=<id> and LATE_DELAY=<s> start that agent late; ROGUE_TARGET and
# ROGUE_AS run mocam_rogue against the run; EXPECT_EQUAL_TO_SIMULATE=1 compares the trace with
# `mocam simulate` to TRACE_TOLERANCE (default 1e-9; 0: to the bit); EXPECT_LIMITS_HELD=1 requires
# every commanded speed and turn rate in trace.csv and summary.json within the robot's limits, and
# some limit reached (limits_check.py, docs/MATH.md E, F); EXPECT_L_MONOTONE=1 requires the recorder's verdict that L never
# rose between recorded rows by more than its tolerance (real time: 1e-3 · max(1, L), the
# recorder's kRealtimeLTolerance, docs/RELIABILITY.md "Real-time L tolerance").
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
scenario=$1; mode=$2; shift 2

mode_args=()
[[ $mode != from-scenario ]] && mode_args=(--mode "$mode")  # else the run block decides

if [[ -n ${REFUSED_DRIVER:-} ]]; then
  # The driver seam speaks a point mass's world velocity: a unicycle's agent refuses it.
  start refusing_coordinator "$MOCAM" coordinator "$scenario" --mode realtime --no-recorder \
    --ready-timeout 60
  start refused_agent "$MOCAM" agent --id "$REFUSED_DRIVER" --plant driver
  wait_for refused_agent 60
  ((STATUS == 2)) || fail "--plant driver for unicycle $REFUSED_DRIVER: exit $STATUS, expected 2"
  grep -q -- "--plant driver: robot $REFUSED_DRIVER is a unicycle" "$WORK/refused_agent.log" ||
    fail "no clear error for --plant driver with unicycle $REFUSED_DRIVER"
  kill -TERM "$(pid_of refusing_coordinator)"
  wait_for refusing_coordinator 30
fi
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

wait_for_team "$scenario" 300
((coordinator_status == 0)) || fail "coordinator exited with $coordinator_status"
((recorder_status == 0)) || fail "recorder exited with $recorder_status"
grep -E "ready check passed|done:" "$WORK/coordinator.log"
grep -q '"converged": true' "$WORK/run/summary.json" || fail "summary: not converged"
for f in trace.csv summary.json scenario.yaml; do
  [[ -s $WORK/run/$f ]] || fail "recorder did not write $f"
done

if [[ ${EXPECT_EQUAL_TO_SIMULATE:-0} == 1 ]]; then
  "$MOCAM" simulate "$scenario" --out "$WORK/sim" --no-plot --quiet >/dev/null
  "$MOCAM_TRACE_COMPARE" "$WORK/run/trace.csv" "$WORK/sim/trace.csv" \
    --tolerance "${TRACE_TOLERANCE:-1e-9}" || fail "the distributed trace differs from mocam simulate"
fi
if [[ ${EXPECT_LIMITS_HELD:-0} == 1 ]]; then
  python3 "$here/limits_check.py" "$WORK/run" --expect-binding ||
    fail "a commanded speed or turn rate exceeds its robot's limit (or none reached one)"
fi
if [[ ${EXPECT_L_MONOTONE:-0} == 1 ]]; then
  grep -E '"(L_monotone|L_monotone_tolerance|max_L_increase|max_ccl_deviation|t_end)"' \
    "$WORK/run/summary.json"
  grep -q '"L_monotone": true' "$WORK/run/summary.json" ||
    fail "L rose by more than the recorder's tolerance x max(1, L)"
fi
if [[ -n ${ROGUE_TARGET:-} ]]; then
  wait_for rogue 30
  ((STATUS == 0)) || fail "the rogue exited with $STATUS"
  cat "$WORK/rogue.log"
  sent=$(grep "^rogue sent:" "$WORK/rogue.log") || fail "the rogue did not say what it sent"
  # Nobody reads an unknown robot's own topic (the rogue's writer there matched no reader), while
  # the target's topic has readers: the coordinator, the recorder, the agents needing the target
  # and the rogue's own.
  grep -qE "rt/mocam/robot/ghost/state 0$" "$WORK/rogue.log" ||
    fail "a reader matched the ghost robot's topic"
  matched=$(sed -nE "s|.*rt/mocam/robot/$ROGUE_TARGET/state ([0-9]+),.*|\1|p" "$WORK/rogue.log")
  ((${matched:-0} >= 3)) || fail "the target's topic had ${matched:-no} readers matched, not >= 3"
  # Each receiver of the target's topic counts every kind the rogue sent, under its cause (the
  # backwards sample comes from another writer than the bound source: foreign_incarnation).
  declare -A cause_of=([non_finite]=non_finite [wrong_run]=wrong_run [wrong_role]=wrong_role
    [wrong_sender]=wrong_sender [foreign_incarnation]=foreign_incarnation
    [wrong_topic]=wrong_topic [backwards]=foreign_incarnation)
  # The state type has no key: the ghost sample on the target's topic shares the readers' cache
  # with the target's samples, and every receiver counts it wrong_topic, in both modes.
  receivers=(coordinator recorder)
  for id in $(robot_ids "$scenario"); do
    grep -q "state topic of $ROGUE_TARGET" "$WORK/agent_$id.log" && receivers+=("agent_$id")
  done
  ((${#receivers[@]} >= 3)) || fail "no agent counted a rejection on $ROGUE_TARGET's topic"
  for receiver in "${receivers[@]}"; do
    report=$(grep -E "${LOG_LINE}admitted [0-9]+ (peer|robot) samples" "$WORK/$receiver.log") ||
      fail "$receiver did not report its admissions"
    echo "$receiver: $report"
    for kind in "${!cause_of[@]}"; do
      n=$(sed -nE "s/.* $kind=([0-9]+).*/\1/p" <<<"$sent")
      ((${n:-0} > 0)) || fail "the rogue sent no $kind sample"
      grep -qE "rejected [0-9]+ ${cause_of[$kind]}(,|$)" <<<"$report" ||
        fail "$receiver counted no ${cause_of[$kind]} (the rogue sent $n $kind)"
    done
  done
fi
echo "PASS"
