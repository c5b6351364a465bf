#!/usr/bin/env bash
# An observed shadowee (docs/DDS.md, "Robot drivers"): paper scenario 2 with the prey `plant:
# observed` in a fleet file, its pose (PoseStamped in "world") from mocam_robot_standin, which
# moves on its own at a constant velocity towards the target and is never commanded; the hunter
# is simulated in its agent and chases the prey as its agent publishes it.
#
# Checked: the prey's agent names its plant (no commands) and never holds; no command reaches the
# robot's command topic; after some seconds the coordinator is stopped (SIGTERM: STOP) and the
# recorder's trace shows the prey where the robot took it, and the hunter on its camouflage
# constraint line (max_ccl_deviation below 0.05 m).
#
#   ros2_observed_run.sh SCENARIO [coordinator options...]
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
: "${MOCAM_ROBOT_STANDIN:?path of mocam_robot_standin}"
scenario=$1; shift

cat >"$WORK/fleet.yaml" <<'EOF'
robots:
  prey:
    plant: observed
    pose: {topic: /walker/pose, type: geometry_msgs/msg/PoseStamped, frame_id: world}
    simulated:  # what `mocam run --simulate-robots` would drive; here mocam_robot_standin moves it
      path: {shape: circle, center: [0, 20], radius: 5, speed: 0.5}
EOF

start coordinator "$MOCAM" coordinator "$scenario" --mode realtime --time-scale 1 "$@"
start recorder "$MOCAM" recorder --out "$WORK/run"
# 0.5 m/s from (0, 25) towards the target (25, 5): (25, −20) / |(25, −20)| × 0.5.
start robot "$MOCAM_ROBOT_STANDIN" --command /walker/cmd_vel --command-type twist \
  --pose /walker/pose --pose-type pose_stamped --frame-id world --x 0 --y 25 \
  --drift-x 0.39043 --drift-y -0.31235
for id in $(robot_ids "$scenario"); do
  start "agent_$id" "$MOCAM" agent --id "$id" --fleet "$WORK/fleet.yaml"
done
wait_log agent_prey "plant observed for prey \(holonomic\): no commands; pose /walker/pose" 60
grep -h "plant observed" "$WORK/agent_prey.log"
wait_log coordinator "progress: t = [5-9]" 60
kill -TERM "$(pid_of coordinator)"
wait_for coordinator 30
wait_for recorder 60
((STATUS == 1)) || fail "the recorder exited with $STATUS, expected 1 (the run was stopped)"
[[ -s $WORK/run/summary.json ]] || fail "the recorder wrote no summary"
for id in $(robot_ids "$scenario"); do wait_for "agent_$id" 30; done
grep -q "holding" "$WORK/agent_prey.log" && fail "the observed prey's agent held"
grep -q "holding" "$WORK/agent_hunter.log" && fail "the hunter held"

kill -TERM "$(pid_of robot)"
wait_for robot 30
last=$(grep -h "last command: " "$WORK/robot.log")
echo "$last"
[[ $last == *"(0 commands)"* ]] || fail "the observed robot was commanded"

# The prey in the trace moved as the robot did (about 0.5 m/s), and the hunter held its line.
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  { t = $col["t"]; x = $col["prey.x"]; y = $col["prey.y"] }
  NR == 2 { t0 = t; x0 = x; y0 = y }
  END {
    speed = sqrt((x - x0) ^ 2 + (y - y0) ^ 2) / (t - t0)
    printf "prey from (%.3f, %.3f) at t = %.2f s to (%.3f, %.3f) at t = %.2f s: %.3f m/s\n",
      x0, y0, t0, x, y, t, speed
    exit !(t - t0 > 3 && speed > 0.4 && speed < 0.6) }' "$WORK/run/trace.csv" ||
  fail "the prey in the trace did not move as its robot did"
ccl=$(grep -o '"max_ccl_deviation": [^,]*' "$WORK/run/summary.json" | awk '{ print $2 }')
echo "max_ccl_deviation = $ccl m"
figure max_ccl_deviation_m "$ccl"
awk -v d="$ccl" 'BEGIN { exit !(d + 0 < 0.05) }' || fail "the hunter left its line (CCL $ccl m)"
echo "PASS"
