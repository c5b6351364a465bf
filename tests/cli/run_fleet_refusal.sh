#!/usr/bin/env bash
# `mocam run --fleet` refuses a fleet that does not fit the run before it starts anything:
# exit 2, the message, no output directory, no process started (no fork or exec under strace).
# Run from the repository root.
#
#   run_fleet_refusal.sh MOCAM CASE
#     lockstep_scenario     a ROS 2 hunter in the lock-step paper scenario 2 (run.mode)
#     scenario_time_scale   a ROS 2 robot in a real-time scenario at time scale 2 (run.time_scale)
#     time_scale_option     the real-time scenario with --time-scale 2
#     mode_option           the real-time scenario with --mode lockstep
#     bad_fleet             a fleet file with a relative topic name
#     simulate_without_fleet  --simulate-robots without --fleet
set -euo pipefail
mocam=$1 case=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

paper=deploy/scenarios/paper-scenario-2-unicycle-hunter.yaml
paper_rt=deploy/scenarios/paper-scenario-2-unicycle-hunter-realtime.yaml
paper_fleet=deploy/fleets/paper-scenario-2-unicycle-hunter.fleet.yaml
why='a run with a ros2 or observed robot'
prefixed=1  # the message is a logged error line (not CLI11's own usage error)
case $case in
  lockstep_scenario)
    args=("$paper" --fleet "$paper_fleet")
    message="$paper_fleet:16:12: robots.hunter.plant = ros2: $why runs in real time: run.mode of the scenario $paper is lockstep (set run.mode: realtime)"
    ;;
  scenario_time_scale)
    scenario=tests/fleets/scenarios/realtime-time-scale-2.yaml
    fleet=tests/fleets/bad/against-ros2-time-scale-2.yaml
    args=("$scenario" --fleet "$fleet")
    message="$fleet:5:12: robots.hunter.plant = ros2: $why runs at the wall clock's pace: run.time_scale of the scenario $scenario is 2 (it must be 1)"
    ;;
  time_scale_option)
    args=("$paper_rt" --fleet "$paper_fleet" --time-scale 2)
    message="--time-scale 2: $why ($paper_fleet) runs at the wall clock's pace; it must be 1"
    ;;
  mode_option)
    args=("$paper_rt" --fleet "$paper_fleet" --mode lockstep)
    message="--mode lockstep: $why ($paper_fleet) runs in real time"
    ;;
  bad_fleet)
    fleet=tests/fleets/bad/topic-relative.yaml
    args=(tests/fleets/scenarios/realtime-mixed.yaml --fleet "$fleet")
    message="$fleet$(head -1 "$fleet" | sed 's/^# expect: //')"
    ;;
  simulate_without_fleet)
    args=("$paper_rt" --simulate-robots)
    message="--simulate-robots requires --fleet"
    prefixed=0
    ;;
  *) fail "unknown case $case" ;;
esac

# Under strace when it works: the run may exec only itself and fork nothing. The control (a
# shell that starts a child) shows the same tracing would see a process start.
tracer=()
if strace -f -qq -o /dev/null true 2>/dev/null; then
  tracer=(strace -f -qq -e trace=execve,fork,vfork,clone,clone3 -o "$work/strace")
  "${tracer[@]}" sh -c '/bin/true; /bin/true'
  grep -qE '^[0-9]+ +(clone|clone3|fork|vfork)\(' "$work/strace" ||
    fail "control: strace saw no process start of sh -c"
else
  echo "note: strace unavailable (or ptrace denied): checking the status, message and out dir"
fi

set +e
"${tracer[@]}" "$mocam" run "${args[@]}" --out "$work/out" >"$work/run.out" 2>"$work/run.err"
status=$?
set -e
cat "$work/run.out" "$work/run.err"
((status == 2)) || fail "mocam run exited with $status, not 2"
grep -qF -- "$message" "$work/run.err" || fail "stderr does not hold '$message'"
if ((prefixed)); then
  grep -qE '^(mocam: |\[mocam run\] )error: ' "$work/run.err" || fail "no error line"
fi
[[ ! -e $work/out ]] || fail "mocam run created its output directory"
[[ ! -s $work/run.out ]] || fail "mocam run printed on stdout (the launch line?)"
if ((${#tracer[@]})); then
  execs=$(grep -cE '^[0-9]+ +execve\(' "$work/strace" || true)
  ((execs == 1)) || fail "mocam run made $execs execve calls (only its own expected)"
  if grep -E '^[0-9]+ +(clone|clone3|fork|vfork)\(' "$work/strace"; then
    fail "mocam run started a process or thread before refusing"
  fi
fi
echo "$case: exit 2, the message, nothing started"
