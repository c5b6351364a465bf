#!/usr/bin/env bash
# A differential drive behind ROS 2 topics, from a fleet file (docs/DDS.md, "Robot drivers"):
# paper scenario 2 with a unicycle hunter (deploy/scenarios/paper-scenario-2-unicycle-hunter.yaml)
# whose agent runs with `--fleet`: TwistStamped in the body frame on /tb3_1/cmd_vel, Odometry in
# "odom" on /tb3_1/odom, the odom frame's origin where the robot was switched on (its axle at
# (−0.1, 2), odom turned by 0.5 rad against the world), and mocam_robot_standin as the robot. The
# prey is not in the file: simulated in its agent.
#
# Checked: a missing fleet file, --fleet with --plant, a fleet file that does not fit the
# scenario (a world-frame command for the unicycle) and `--plant driver` for the unicycle exit 2
# with the reason; the run under way commands the robot (v, ω) within
# its limits (0.26 m/s, 1.82 rad/s) with nothing clamped and without holding; SIGTERM to the
# hunter's agent leaves a zero command last on the topic.
#
#   ros2_fleet_run.sh SCENARIO [coordinator options...]
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
: "${MOCAM_ROBOT_STANDIN:?path of mocam_robot_standin}"
scenario=$1; shift

cat >"$WORK/fleet.yaml" <<'EOF'
robots:
  hunter:
    plant: ros2
    command: {topic: /tb3_1/cmd_vel, type: geometry_msgs/msg/TwistStamped, frame: body}
    pose: {topic: /tb3_1/odom, type: nav_msgs/msg/Odometry, frame_id: odom, origin: [-0.1, 2, 0.5]}
EOF
sed -e 's/frame: body/frame: world/' "$WORK/fleet.yaml" >"$WORK/world-fleet.yaml"

# --- bad fleet files: exit 2
set +e
"$MOCAM" agent --id hunter --fleet "$WORK/missing.yaml" >"$WORK/missing.log" 2>&1
status=$?
set -e
((status == 2)) || { cat "$WORK/missing.log"; fail "a missing fleet file: exit $status, expected 2"; }
grep -q "missing.yaml" "$WORK/missing.log" || fail "the missing fleet file is not named"
set +e
"$MOCAM" agent --id hunter --fleet "$WORK/fleet.yaml" --plant driver >"$WORK/both.log" 2>&1
status=$?
set -e
((status == 2)) || { cat "$WORK/both.log"; fail "--fleet with --plant: exit $status, expected 2"; }
start bad_coordinator "$MOCAM" coordinator "$scenario" --mode realtime --time-scale 1 \
  --no-recorder --ready-timeout 60
start bad_agent "$MOCAM" agent --id hunter --fleet "$WORK/world-fleet.yaml"
wait_for bad_agent 60
((STATUS == 2)) || fail "a world-frame command for a unicycle: exit $STATUS, expected 2"
grep -q "world-fleet.yaml:4:.*a world-frame velocity is for a holonomic robot" \
  "$WORK/bad_agent.log" || fail "no FILE:LINE error for a world-frame command of a unicycle"
grep -h "does not fit" "$WORK/bad_agent.log"
# `--plant driver` (a world-frame Twist) for the unicycle: refused, pointing to --fleet.
start driver_agent "$MOCAM" agent --id hunter --plant driver
wait_for driver_agent 60
((STATUS == 2)) || fail "--plant driver for a unicycle: exit $STATUS, expected 2"
grep -q -- "--plant driver: robot hunter is a unicycle .*--fleet FILE" "$WORK/driver_agent.log" ||
  fail "no clear error for --plant driver with a unicycle"
kill -TERM "$(pid_of bad_coordinator)"
wait_for bad_coordinator 30

# --- the run
start coordinator "$MOCAM" coordinator "$scenario" --mode realtime --time-scale 1 --no-recorder \
  "$@"
# In odom the robot starts at the origin facing along odom x turned by −0.5 rad: heading 0 in
# the world, as the scenario says.
start robot "$MOCAM_ROBOT_STANDIN" --command /tb3_1/cmd_vel --command-type twist_stamped \
  --pose /tb3_1/odom --pose-type odometry --frame-id odom --kinematics unicycle \
  --x 0 --y 0 --yaw -0.5
start agent_hunter "$MOCAM" agent --id hunter --fleet "$WORK/fleet.yaml"
start agent_prey "$MOCAM" agent --id prey --fleet "$WORK/fleet.yaml"
wait_log agent_hunter "plant ros2 for hunter \(unicycle\): command /tb3_1/cmd_vel \(rt/tb3_1/cmd_vel, geometry_msgs/msg/TwistStamped, frame body, frame_id 'base_link'\); pose /tb3_1/odom \(rt/tb3_1/odom, nav_msgs/msg/Odometry, frame_id 'odom', origin \(-0.1, 2, 0.5 rad\)\)" 60
grep -h "plant ros2 for" "$WORK/agent_hunter.log"
grep -q "plant ros2\|plant observed" "$WORK/agent_prey.log" && fail "the prey is not simulated"
wait_log robot "first moving command" 60
wait_log coordinator "progress: t = [5-9]" 60  # seconds of the run
grep -q "holding" "$WORK/agent_hunter.log" && fail "the hunter held during the run"
grep -q "warning: clamped" "$WORK/agent_hunter.log" && fail "commands were clamped"

kill -TERM "$(pid_of agent_hunter)"
wait_for agent_hunter 30
((STATUS == 1)) || fail "the hunter's agent exited with $STATUS after SIGTERM, expected 1"
wait_log robot "zero command after" 5
sleep 1
kill -TERM "$(pid_of robot)"
wait_for robot 30
last=$(grep -h "last command: " "$WORK/robot.log")
echo "$last"
[[ $last == *"last command: linear.x=0 linear.y=0 angular.z=0 "* ]] ||
  fail "the last command the robot received is not zero"
awk -v line="$last" 'BEGIN {
    if (!match(line, /\|linear.x\|=[^ ]+/)) exit 1; v = substr(line, RSTART + 11, RLENGTH - 11)
    if (!match(line, /\|linear.y\|=[^ ]+/)) exit 1; vy = substr(line, RSTART + 11, RLENGTH - 11)
    if (!match(line, /\|angular.z\|=[^ ]+/)) exit 1; w = substr(line, RSTART + 12, RLENGTH - 12)
    printf "peaks: |v| %s m/s (limit 0.26), |w| %s rad/s (limit 1.82)\n", v, w
    exit !(v + 0 > 0 && v + 0 <= 0.26 && w + 0 <= 1.82 && vy + 0 == 0) }' ||
  fail "the commands exceeded the robot's limits, moved it sideways, or never moved it"
echo "PASS"
