#!/usr/bin/env bash
# run_across.sh --fleet refuses a fleet that cannot place or run the scenario with exit status 2
# and the message (FILE:LINE:COLUMN from `mocam fleet hosts`), before it makes any namespace or
# starts anything. Needs neither root nor a network.
here=$(cd "$(dirname "$0")" && pwd)
source "$here/netns_lib.sh"
scenario=$SCENARIOS/paper-scenario-1.yaml  # robots prey, hunter; lock-step
paper2_rt=$SCENARIOS/paper-scenario-2-unicycle-hunter-realtime.yaml
paper2_fleet=$ROOT/deploy/fleets/paper-scenario-2-unicycle-hunter.fleet.yaml

n=0
# expect_refused EXPECTED_MESSAGE_PART FLEET_TEXT [SCENARIO [ARGS...]]: refused with that message.
expect_refused() {
  local want=$1 text=$2 file s=${3:-$scenario}
  shift 2
  (($#)) && shift
  n=$((n + 1))
  file=$WORK/fleet$n.yaml
  printf '%s\n' "$text" >"$file"
  set +e
  "$RUN_ACROSS" "$s" --fleet "$file" --out "$WORK/out$n" "$@" >"$WORK/err$n" 2>&1
  local status=$?
  set -e
  ((status == 2)) || fail "case $n: status $status, expected 2 ($(cat "$WORK/err$n"))"
  grep -qF -- "$want" "$WORK/err$n" || fail "case $n: no '$want' in: $(cat "$WORK/err$n")"
  [[ ! -e $WORK/out$n ]] || fail "case $n: the output directory was made"
  echo "case $n refused: $(head -n 1 "$WORK/err$n")"
}

hosts=$'coordinator: {host: h1}\nrecorder: {host: h1}'
ok="$hosts"$'\nrobots:\n  prey: {host: h2}\n  hunter: {host: h3}'
expect_refused "fleet$((n + 1)).yaml:4:3: robots.hunter: robot of the scenario not listed" \
  "$hosts"$'\nrobots:\n  prey: {host: h2}'
expect_refused ":5:11: robots.hunter.host: required key is missing; required for a run across test-bed hosts" \
  "$hosts"$'\nrobots:\n  prey: {host: h2}\n  hunter: {plant: sim}'
expect_refused ":1:1: coordinator: required key is missing" \
  $'recorder: {host: h1}\nrobots:\n  prey: {host: h2}\n  hunter: {host: h3}'
expect_refused ":6:9: robots.wolf: no robot of the scenario $scenario has this id" "$ok"$'\n  wolf: {host: h2}'
expect_refused ":4:16: robots.prey.host = h65: must be a test-bed host h1..h64" \
  "$hosts"$'\nrobots:\n  prey: {host: h65}\n  hunter: {host: h3}'
expect_refused ":3:1: robot: unknown key" $'coordinator: {host: h1}\nrecorder: {host: h1}\nrobot: {}'
expect_refused ":6:12: robots.hunter.plant = ros2: the commands sent to a robot must be bounded: shadowers[0] 'hunter' has no max_speed" \
  "$hosts"$'\nrobots:\n  prey: {host: h2}\n  hunter:\n    plant: ros2\n    host: h3\n    command: {topic: /h/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}\n    pose: {topic: /h/pose, type: geometry_msgs/msg/PoseStamped}'
expect_refused "--mode lockstep: ros2 or observed robots ( hunter ) run in real time" \
  "$(cat "$paper2_fleet")" "$paper2_rt" --mode lockstep
expect_refused "--time-scale 2: ros2 or observed robots ( hunter ) run at time scale 1" \
  "$(cat "$paper2_fleet")" "$paper2_rt" -- --time-scale 2

# The command line around the fleet.
expect_usage() {
  local want=$1 status
  shift
  set +e
  "$RUN_ACROSS" "$@" >"$WORK/usage.err" 2>&1
  status=$?
  set -e
  ((status == 2)) || fail "'$*': status $status, expected 2"
  grep -qF -- "$want" "$WORK/usage.err" || fail "'$*': no '$want' in: $(cat "$WORK/usage.err")"
  echo "refused: $(head -n 1 "$WORK/usage.err")"
}
printf '%s\n' "$ok" >"$WORK/ok.yaml"
expect_usage "fleet file '$WORK/missing.yaml' cannot be read" "$scenario" --fleet "$WORK/missing.yaml" --out "$WORK/o"
expect_usage "--placement or --fleet, not both" "$scenario" --fleet "$WORK/ok.yaml" \
  --placement "$ROOT/deploy/netns/paper-scenario-1.placement.yaml" --out "$WORK/o"
expect_usage "--simulate-robots needs --fleet" "$scenario" --simulate-robots \
  --placement "$ROOT/deploy/netns/paper-scenario-1.placement.yaml" --out "$WORK/o"
expect_usage "--hosts 2, but the fleet uses h3" "$scenario" --fleet "$WORK/ok.yaml" --out "$WORK/o" \
  --hosts 2
[[ ! -e $WORK/o ]] || fail "an output directory was made"
echo "PASS"
