#!/usr/bin/env bash
# run_across.sh refuses a bad placement file with exit status 2, naming the file, the line and
# the rule, before it makes any namespace or starts anything. Needs neither root nor a network.
here=$(cd "$(dirname "$0")" && pwd)
source "$here/netns_lib.sh"
scenario=$SCENARIOS/paper-scenario-1.yaml  # robots prey, hunter

n=0
# expect_refused EXPECTED_MESSAGE_PART PLACEMENT_TEXT: the placement is refused with that message.
expect_refused() {
  local want=$1 file
  n=$((n + 1))
  file=$WORK/placement$n.yaml
  printf '%s\n' "$2" >"$file"
  set +e
  "$RUN_ACROSS" "$scenario" --placement "$file" --out "$WORK/out$n" >"$WORK/err$n" 2>&1
  local status=$?
  set -e
  ((status == 2)) || fail "case $n: status $status, expected 2 ($(cat "$WORK/err$n"))"
  grep -qF -- "$want" "$WORK/err$n" || fail "case $n: no '$want' in: $(cat "$WORK/err$n")"
  [[ ! -e $WORK/out$n ]] || fail "case $n: the output directory was made"
  echo "case $n refused: $(head -n 1 "$WORK/err$n")"
}

ok=$'coordinator: h1\nrecorder: h1\nrobots:\n  prey: h2\n  hunter: h3'
expect_refused "robots of the scenario not placed: hunter" $'coordinator: h1\nrecorder: h1\nrobots:\n  prey: h2'
expect_refused "robots not in the scenario: wolf" "$ok"$'\n  wolf: h2'
expect_refused "'prey' placed twice" "$ok"$'\n  prey: h3'
expect_refused "no 'coordinator: hN'" $'recorder: h1\nrobots:\n  prey: h2\n  hunter: h3'
expect_refused "no 'recorder: hN'" $'coordinator: h1\nrobots:\n  prey: h2\n  hunter: h3'
expect_refused ":2: 'host2' is not a host" $'coordinator: h1\nrecorder: host2\nrobots:\n  prey: h2\n  hunter: h3'
expect_refused ":1: 'h0' is not a host" $'coordinator: h0\nrecorder: h1\nrobots:\n  prey: h2\n  hunter: h3'
expect_refused ":1: 'h65' is not a host" $'coordinator: h65\nrecorder: h1\nrobots:\n  prey: h2\n  hunter: h3'
expect_refused "unknown key 'prey'" $'coordinator: h1\nrecorder: h1\nprey: h2\nrobots:\n  hunter: h3'
expect_refused "unknown key 'coordinater'" $'coordinater: h1\nrecorder: h1\nrobots:\n  prey: h2\n  hunter: h3'
expect_refused ":4: a tab" $'coordinator: h1\nrecorder: h1\nrobots:\n\tprey: h2\n  hunter: h3'
expect_refused "'coordinator' placed twice" $'coordinator: h1\ncoordinator: h2\nrecorder: h1\nrobots:\n  prey: h2\n  hunter: h3'
expect_refused "expected 'KEY: hN'" $'coordinator: h1\nrecorder: h1\n  prey: h2\nrobots:\n  hunter: h3'
expect_refused "'robots:' takes the robots on the lines below" $'coordinator: h1\nrecorder: h1\nrobots: prey'
expect_refused "'\"h2\"' is not a host" $'coordinator: h1\nrecorder: h1\nrobots:\n  prey: "h2"\n  hunter: h3'
expect_refused "no 'coordinator: hN'" "# only a comment"

# The command line around the placement.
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
expect_usage "cannot be read" "$scenario" --placement "$WORK/missing.yaml" --out "$WORK/o"
expect_usage "--hosts 2, but the placement uses h3" "$scenario" --placement "$WORK/ok.yaml" \
  --out "$WORK/o" --hosts 2
expect_usage "--discovery must be multicast, peers or server" "$scenario" \
  --placement "$WORK/ok.yaml" --out "$WORK/o" --discovery broadcast
expect_usage "--domain must be 0..232" "$scenario" --placement "$WORK/ok.yaml" --out "$WORK/o" \
  --domain 233
expect_usage "the scenario does not validate" "$WORK/ok.yaml" --placement "$WORK/ok.yaml" \
  --out "$WORK/o"
[[ ! -e $WORK/o ]] || fail "an output directory was made"
echo "PASS"
