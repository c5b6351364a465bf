#!/usr/bin/env bash
# A mixed team across hosts from a fleet file: paper scenario 2 in real time with its hunter a
# ROS 2 differential drive (TwistStamped commands, Odometry poses, deploy/fleets), behind a
# stand-in `mocam robot` on the hunter's host:
#
#   run_across.sh SCENARIO --fleet FLEET --simulate-robots
#
# The hosts are the fleet's (coordinator and recorder on h1, prey on h2, hunter and its robot on
# h3). The run must converge, every process end with 0, the robot's last command be zero, and no
# file be left in any host's /dev/shm.
here=$(cd "$(dirname "$0")" && pwd)
source "$here/netns_lib.sh"
require_testbed
# The stand-in and the agent's --fleet come with `mocam robot` (docs/ROBOTS.md).
"$MOCAM" --help | grep -qE '^  robot ' || skip "this mocam has no 'robot' command"

scenario=$SCENARIOS/paper-scenario-2-unicycle-hunter-realtime.yaml
fleet=$ROOT/deploy/fleets/paper-scenario-2-unicycle-hunter.fleet.yaml
set +e
"$RUN_ACROSS" "$scenario" --fleet "$fleet" --simulate-robots --out "$WORK/run" --no-plot \
  --domain "$MOCAM_DOMAIN_ID" --timeout 400
status=$?
set -e
((status == 0)) || fail "run_across.sh exited with $status"
grep -q '"converged": true' "$WORK/run/summary.json" || fail "summary: not converged"
# shellcheck disable=SC1091  # written by run_across.sh: the statuses, shm_left, ...
source "$WORK/run/testbed.env"
# shellcheck disable=SC2154  # from testbed.env
{
  ((agent_status_prey == 0 && agent_status_hunter == 0)) || fail "an agent failed"
  ((robot_status_hunter == 0)) || fail "the stand-in robot exited with $robot_status_hunter"
  [[ -z $shm_left ]] || fail "left in the hosts' /dev/shm: $shm_left"
}
logs=$WORK/run/logs
grep -q "/tb3_1/cmd_vel" "$logs/agent_hunter.log" ||
  fail "the hunter's agent does not name the fleet's command topic /tb3_1/cmd_vel"
grep -qE "${LOG_LINE}last command: v=0 omega=0" "$logs/robot_hunter.log" ||
  fail "the robot's last command was not zero: $(grep 'last command' "$logs/robot_hunter.log")"
# shellcheck disable=SC2154  # from testbed.env
echo "FIGURE fleet_run ready_ms=$ready_ms coordinator_s=$coordinator_s total_s=$total_s"
echo "PASS"
