#!/usr/bin/env bash
# A ROS 2 robot is stopped when its agent is ended by a signal (docs/DDS.md, "Robot drivers",
# safety): a real-time run where robot ROBOT's agent runs with `--plant driver` (a world-frame
# Twist on /mocam/robot/ROBOT/cmd_vel, PoseStamped on /mocam/robot/ROBOT/pose) and
# mocam_robot_standin is the robot; mid-run, while the robot is moving, the agent gets SIGNAL
# (TERM or INT). The last command the robot received must be zero, and nothing may follow it.
# First: the agent refuses a run at a time scale other than 1 (exit 2, a clear message).
#
#   ros2_agent_signal.sh SCENARIO ROBOT X Y SIGNAL [coordinator options...]
#
# X Y: ROBOT's initial position in SCENARIO (where the stand-in robot starts).
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
: "${MOCAM_ROBOT_STANDIN:?path of mocam_robot_standin}"
scenario=$1; robot=$2; x=$3; y=$4; signal=$5; shift 5

# --- a ROS 2 plant in a run at time scale 5: the agent refuses (exit 2)
start scaled_coordinator "$MOCAM" coordinator "$scenario" --mode realtime --time-scale 5 \
  --no-recorder --ready-timeout 60
start scaled_agent "$MOCAM" agent --id "$robot" --plant driver
wait_for scaled_agent 60
((STATUS == 2)) || fail "--plant driver at time scale 5: exit $STATUS, expected 2"
grep -q -- "--plant driver: robot $robot is plant ros2, which needs time scale 1" \
  "$WORK/scaled_agent.log" || fail "no clear error for --plant driver at time scale 5"
grep -h "needs time scale 1" "$WORK/scaled_agent.log"
kill -TERM "$(pid_of scaled_coordinator)"
wait_for scaled_coordinator 30

# --- the run, at time scale 1
start coordinator "$MOCAM" coordinator "$scenario" --mode realtime --time-scale 1 --no-recorder \
  "$@"
start robot "$MOCAM_ROBOT_STANDIN" --command "/mocam/robot/$robot/cmd_vel" --command-type twist \
  --pose "/mocam/robot/$robot/pose" --pose-type pose_stamped --frame-id world --x "$x" --y "$y"
for id in $(robot_ids "$scenario"); do
  if [[ $id == "$robot" ]]; then
    start "agent_$id" "$MOCAM" agent --id "$id" --plant driver
  else
    start "agent_$id" "$MOCAM" agent --id "$id"
  fi
done
wait_log "agent_$robot" "plant ros2 for $robot \(holonomic\): command /mocam/robot/$robot/cmd_vel" 60
grep -h "plant ros2 for" "$WORK/agent_$robot.log"
wait_log robot "first moving command" 60
wait_log coordinator "progress: t = [1-9]" 60  # well into the run: the robot is moving
grep -q "zero command after" "$WORK/robot.log" && fail "the robot was stopped before the signal"

kill -"$signal" "$(pid_of "agent_$robot")"
signalled_at=$(now_s)
wait_for "agent_$robot" 30
echo "agent $robot exited with $STATUS after SIG$signal"
((STATUS == 1)) || fail "the agent exited with $STATUS after SIG$signal, expected 1"
t_zero=$(wait_log_time robot "zero command after" 5)
figure zero_command_after_signal_ms "$(ms_between "$signalled_at" "$t_zero")"
grep -q "warning: clamped" "$WORK/agent_$robot.log" &&
  fail "commands were clamped: the law's own scale should have kept them within the limits"

sleep 1  # nothing may come after the zero command
kill -TERM "$(pid_of robot)"
wait_for robot 30
((STATUS == 0)) || fail "the robot stand-in exited with $STATUS"
last=$(grep -h "last command: " "$WORK/robot.log")
echo "$last"
[[ $last == *"last command: linear.x=0 linear.y=0 angular.z=0 "* ]] ||
  fail "the last command the robot received is not zero"
echo "PASS"
