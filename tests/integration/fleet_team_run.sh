#!/usr/bin/env bash
# A mixed team from a fleet file (docs/ROBOTS.md): every agent runs with `--fleet FLEET`, and each
# ROS 2 robot of the fleet is `mocam robot --id ID --fleet FLEET`, the simulated robot that speaks
# exactly its fleet entry's topics, types and frames (as `mocam run --simulate-robots` starts it).
# The processes are started one by one, as on separate machines; with VIA_RUN=1 by one command,
# `mocam run SCENARIO --mode realtime --fleet FLEET --simulate-robots` (docs/LAUNCHER.md).
#
#   fleet_team_run.sh SCENARIO FLEET ID:FRAME... [-- coordinator options...]
#
# ID:FRAME names each ros2 robot and its command frame (body: a differential drive, whose last
# command line reads v=… omega=…; world: a holonomic robot, linear=(…)). Checked: every ros2
# robot's agent uses its fleet interface and its robot receives commands; the run converges
# (recorder summary); with EXPECT_LIMITS_HELD=1 every commanded speed and turn rate is within
# its limit and some limit is reached (limits_check.py); at the end each robot's last command,
# the zero its agent sent on leaving, is zero, and the robot exits 0 on SIGTERM (VIA_RUN: the
# launcher stops it; the last-command line, which it writes only on leaving cleanly, is checked).
# EXPECT_BAG="TOPIC=TYPE ..." also checks that the run's bag (DIR/bag) holds those topics.
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
scenario=$1; fleet=$2; shift 2
ros2=()
while (($# > 0)) && [[ $1 != -- ]]; do ros2+=("$1"); shift; done
(($# > 0)) && shift  # --
((${#ros2[@]} > 0)) || fail "no ros2 robot named"

if [[ ${VIA_RUN:-0} == 1 ]]; then
  # The launcher starts the stand-ins, the agents, the recorder and the coordinator, and stops
  # the stand-ins (SIGTERM) after the coordinator; every line carries its process's name.
  start run "$MOCAM" run "$scenario" --mode realtime --fleet "$fleet" --simulate-robots \
    --out "$WORK/run" "$@"
  wait_for run 300
  run_status=$STATUS
  for entry in "${ros2[@]}"; do
    id=${entry%%:*}
    grep -h "^\[agent $id\] plant ros2 for $id " "$WORK/run.log" ||
      fail "agent $id does not use its fleet interface"
    grep -h "^\[robot $id\] driving $id from " "$WORK/run.log" || fail "no stand-in robot $id"
    grep -q "^\[robot $id\] first command received" "$WORK/run.log" ||
      fail "robot $id received no command"
    grep "^\[robot $id\] " "$WORK/run.log" >"$WORK/robot_$id.log"
  done
  ((run_status == 0)) || fail "mocam run exited with $run_status"
else
  start coordinator "$MOCAM" coordinator "$scenario" "$@"
  start recorder "$MOCAM" recorder --out "$WORK/run"
  for id in $(robot_ids "$scenario"); do
    start "agent_$id" "$MOCAM" agent --id "$id" --fleet "$fleet"
  done
  for entry in "${ros2[@]}"; do
    start "robot_${entry%%:*}" "$MOCAM" robot --id "${entry%%:*}" --fleet "$fleet"
  done
  for entry in "${ros2[@]}"; do
    id=${entry%%:*}
    wait_log "agent_$id" "plant ros2 for $id " 60
    grep -h "plant ros2 for $id " "$WORK/agent_$id.log"
    wait_log "robot_$id" "driving $id from " 60
    grep -h "driving $id from " "$WORK/robot_$id.log"
    wait_log "robot_$id" "first command received" 60
  done
  wait_for_team "$scenario" 300
  ((coordinator_status == 0)) || fail "coordinator exited with $coordinator_status"
  ((recorder_status == 0)) || fail "recorder exited with $recorder_status"
fi
grep -q '"converged": true' "$WORK/run/summary.json" || fail "summary: not converged"
grep -E '"(converged|t_end)"' "$WORK/run/summary.json"
if [[ ${EXPECT_LIMITS_HELD:-0} == 1 ]]; then
  python3 "$here/limits_check.py" "$WORK/run" --expect-binding ||
    fail "a commanded speed or turn rate exceeds its robot's limit (or none reached one)"
fi

for entry in "${ros2[@]}"; do
  id=${entry%%:*} frame=${entry##*:}
  if [[ ${VIA_RUN:-0} != 1 ]]; then
    kill -TERM "$(pid_of "robot_$id")"
    wait_for "robot_$id" 30
    ((STATUS == 0)) || fail "robot $id exited with $STATUS"
  fi
  grep -h "last command:\|stopped at" "$WORK/robot_$id.log"
  case $frame in
    body) zero="last command: v=0 omega=0, " ;;
    world) zero="last command: linear=\(0,0\), " ;;
    *) fail "frame of $id: '$frame', expected body or world" ;;
  esac
  grep -qE "${LOG_LINE}${zero}" "$WORK/robot_$id.log" ||
    fail "the last command robot $id received is not zero"
done
if [[ -n ${EXPECT_BAG:-} ]]; then
  # The run's bag: each TOPIC=TYPE of EXPECT_BAG recorded (the ROS 2 robots' command and pose
  # topics under their fleet names and ROS types), every message decoded.
  expects=()
  for e in $EXPECT_BAG; do expects+=(--expect "$e"); done
  "$MOCAM_BAG_CHECK" "$WORK/run/bag" "${expects[@]}" || fail "the run's bag"
fi
echo "PASS"
