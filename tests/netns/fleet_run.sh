#!/usr/bin/env bash
# A mixed team across hosts from a fleet file, each ROS 2 robot behind a stand-in `mocam robot`
# on its robot's host:
#
#   fleet_run.sh SCENARIO FLEET ID:FRAME...   →   run_across.sh SCENARIO --fleet FLEET --simulate-robots
#
# ID:FRAME names each ros2 robot and its command frame (body: a differential drive, whose last
# command line reads v=0 omega=0; world: a holonomic robot, linear=(0,0)). The hosts are the
# fleet's. The run must converge, every process end with 0, each robot's agent name its fleet
# command topic, each robot's last command be zero, and no file be left in any host's /dev/shm.
here=$(cd "$(dirname "$0")" && pwd)
source "$here/netns_lib.sh"
require_testbed
scenario=$1; fleet=$2; shift 2
(($# > 0)) || fail "no ros2 robot named"

set +e
"$RUN_ACROSS" "$scenario" --fleet "$fleet" --simulate-robots --out "$WORK/run" --no-plot \
  --domain "$MOCAM_DOMAIN_ID" --timeout 400
status=$?
set -e
((status == 0)) || fail "run_across.sh exited with $status"
grep -q '"converged": true' "$WORK/run/summary.json" || fail "summary: not converged"
# shellcheck disable=SC1091  # written by run_across.sh: the statuses, shm_left, ...
source "$WORK/run/testbed.env"
logs=$WORK/run/logs
for id in $("$MOCAM" validate --robots "$scenario"); do
  status_var=agent_status_$id
  ((${!status_var} == 0)) || fail "agent $id exited with ${!status_var}"
done
# shellcheck disable=SC2154  # from testbed.env
[[ -z $shm_left ]] || fail "left in the hosts' /dev/shm: $shm_left"
for entry in "$@"; do
  id=${entry%%:*} frame=${entry##*:}
  status_var=robot_status_$id
  ((${!status_var} == 0)) || fail "the stand-in robot $id exited with ${!status_var}"
  topic=$(sed -nE "s|.*plant ros2 for $id .*: command (/[^ ]*) \(.*|\1|p" "$logs/agent_$id.log" | head -n 1)
  grep -q "plant ros2 for $id " "$logs/agent_$id.log" && [[ -n $topic ]] ||
    fail "the agent of $id does not name its fleet command topic"
  case $frame in
    body) zero="last command: v=0 omega=0" ;;
    world) zero="last command: linear=\(0,0\)" ;;
    *) fail "unknown frame '$frame' for $id" ;;
  esac
  grep -qE "${LOG_LINE}$zero" "$logs/robot_$id.log" ||
    fail "robot $id's last command was not zero: $(grep 'last command' "$logs/robot_$id.log")"
  echo "robot $id on $topic: $(grep -h 'last command' "$logs/robot_$id.log")"
done
# shellcheck disable=SC2154  # from testbed.env
echo "FIGURE fleet_run ready_ms=$ready_ms coordinator_s=$coordinator_s total_s=$total_s"
echo "PASS"
