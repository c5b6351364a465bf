#!/usr/bin/env bash
# The robot driver seam (docs/DDS.md, "Robot drivers"): a real-time run where robot ROBOT's
# agent runs with `--plant driver` and `mocam robot` is its robot (the simulated stand-in for a
# ROS 2 robot, without a fleet file: Twist in the world frame in, PoseStamped out); the other
# robots are simulated in their agents.
#
#   robot_run.sh SCENARIO ROBOT [coordinator options...]
#
# Checked: bad robot options exit 2; no scenario in time exits 1; `--plant driver` with a
# lock-step run exits 2 with a clear error; the real-time run converges (recorder summary); the
# agent leaves the robot a zero command (its last-command line). With KILL_ROBOT=1 the robot is
# SIGKILLed mid-run: the agent holds with a reason naming the stale pose; a restarted robot
# continues where the robot was and the agent resumes.
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
scenario=$1; robot=$2; shift 2

# --- bad options: exit 2 before any DDS
expect_exit_2() {
  local what=$1 pattern=$2; shift 2
  set +e; "$@" >"$WORK/bad.log" 2>&1; local status=$?; set -e
  ((status == 2)) || { cat "$WORK/bad.log"; fail "$what: exit $status, expected 2"; }
  grep -qE -- "$pattern" "$WORK/bad.log" || { cat "$WORK/bad.log"; fail "$what: no '$pattern'"; }
}
expect_exit_2 "--x without --y" "--x and --y go together" "$MOCAM" robot --id "$robot" --x 1
expect_exit_2 "--heading without --x --y" "--heading goes with --x and --y" \
  "$MOCAM" robot --id "$robot" --heading 1
expect_exit_2 "a bad robot id" "--id 1bad: must be" "$MOCAM" robot --id 1bad --x 0 --y 0
expect_exit_2 "a zero rate" "--rate" "$MOCAM" robot --id "$robot" --x 0 --y 0 --rate 0
expect_exit_2 "a missing fleet file" "no-such.fleet.yaml" \
  "$MOCAM" robot --id "$robot" --fleet "$WORK/no-such.fleet.yaml"
expect_exit_2 "a bad plant" "--plant" "$MOCAM" agent --id "$robot" --plant robot

# --- no scenario in time (no coordinator yet): exit 1
set +e; "$MOCAM" robot --id "$robot" --scenario-timeout 1 >"$WORK/no_scenario.log" 2>&1
status=$?; set -e
((status == 1)) || { cat "$WORK/no_scenario.log"; fail "no scenario: exit $status, expected 1"; }
grep -q "no valid scenario within 1 s" "$WORK/no_scenario.log" ||
  { cat "$WORK/no_scenario.log"; fail "no scenario: no clear error"; }

# --- a driver plant in a lock-step run: the agent refuses (exit 2)
start lockstep_coordinator "$MOCAM" coordinator "$scenario" --mode lockstep --no-recorder \
  --ready-timeout 60
start lockstep_agent "$MOCAM" agent --id "$robot" --plant driver
wait_for lockstep_agent 60
((STATUS == 2)) || fail "--plant driver in a lock-step run: exit $STATUS, expected 2"
grep -q -- "--plant driver: robot $robot is plant ros2, which needs a real-time run" "$WORK/lockstep_agent.log" ||
  fail "no clear error for --plant driver in a lock-step run"
kill -TERM "$(pid_of lockstep_coordinator)"
wait_for lockstep_coordinator 30

# --- the run
start coordinator "$MOCAM" coordinator "$scenario" --mode realtime "$@"
start recorder "$MOCAM" recorder --out "$WORK/run"
start robot "$MOCAM" robot --id "$robot"  # start position from the scenario
for id in $(robot_ids "$scenario"); do
  if [[ $id == "$robot" ]]; then
    start "agent_$id" "$MOCAM" agent --id "$id" --plant driver
  else
    start "agent_$id" "$MOCAM" agent --id "$id"
  fi
done
wait_log robot "driving $robot from " 60
start_position() { grep -o "driving $robot from ([^)]*)" "$WORK/$1.log"; }
initial=$(start_position robot)
echo "$initial"
grep -q "holonomic, commands geometry_msgs/msg/Twist on /mocam/robot/$robot/cmd_vel (world frame)" \
  "$WORK/robot.log" || fail "the robot does not speak the default interface"
wait_log robot "first command received" 60
wait_log "agent_$robot" "plant ros2 for $robot .holonomic.: command /mocam/robot/$robot/cmd_vel" 10
robot_log=robot

if [[ ${KILL_ROBOT:-0} == 1 ]]; then
  wait_log coordinator "progress: t = [1-9]" 60  # well into the run
  count_resumed() { grep -c "${LOG_LINE}resumed" "$WORK/agent_$robot.log" || true; }
  resumed_before=$(count_resumed)
  kill_hard robot
  echo "killed the robot $robot at $KILLED_AT"
  t_hold=$(wait_log_time "agent_$robot" "holding: pose of $robot on /mocam/robot/$robot/pose is [0-9]+ ms old" 10)
  figure hold_after_kill_ms "$(ms_between "$KILLED_AT" "$t_hold")"
  grep -h "holding: pose of $robot" "$WORK/agent_$robot.log" | tail -n 1
  sleep 1  # the robot is down for a while; the agent keeps holding
  (($(count_resumed) == resumed_before)) || fail "the agent resumed without its robot"
  start robot_restarted "$MOCAM" robot --id "$robot"
  wait_log robot_restarted "starting at the robot's latest state, published by its agent" 30
  wait_log robot_restarted "driving $robot from " 10
  restarted=$(start_position robot_restarted)
  echo "restarted: $restarted"
  [[ $restarted != "$initial" ]] ||
    fail "the restarted robot started at the initial position, not where the robot was"
  deadline=$((SECONDS + 10))
  until (($(count_resumed) > resumed_before)); do
    ((SECONDS < deadline)) || fail "the agent did not resume after the robot restarted"
    sleep 0.05
  done
  figure resume_after_restart yes
  robot_log=robot_restarted
fi

wait_for_team "$scenario" 300
((coordinator_status == 0)) || fail "coordinator exited with $coordinator_status"
((recorder_status == 0)) || fail "recorder exited with $recorder_status"
grep -q '"converged": true' "$WORK/run/summary.json" || fail "summary: not converged"
grep -E '"(converged|t_end|L_monotone|max_L_increase)"' "$WORK/run/summary.json"
# The robot runs until told to stop (as a robot's driver would); it then exits 0 and names the
# last command it received: the zero the agent sent on leaving.
kill -TERM "$(pid_of "$robot_log")"
wait_for "$robot_log" 30
((STATUS == 0)) || fail "the robot exited with $STATUS"
grep -h "last command:\|stopped at" "$WORK/$robot_log.log"
grep -q "${LOG_LINE}last command: linear=(0,0), " "$WORK/$robot_log.log" ||
  fail "the last command the robot received is not zero"
echo "PASS"
