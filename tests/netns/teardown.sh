#!/usr/bin/env bash
# The test bed leaves nothing behind when a run is interrupted or fails: no namespace, no link,
# no process, no state. Two runs of paper scenario 1 across three hosts:
#   1. interrupted by SIGINT once it has started (run_across.sh exits 130);
#   2. failing: the coordinator is still running when --timeout 3 expires (exit 1).
# After each: no namespace mocam-TAG-*, no /run/mocam-testbed/TAG, none of the processes that ran
# on the hosts alive, and no interface of the test bed in this (root) namespace.
here=$(cd "$(dirname "$0")" && pwd)
source "$here/netns_lib.sh"
require_testbed
scenario=$SCENARIOS/paper-scenario-1.yaml
placement=$ROOT/deploy/netns/paper-scenario-1.placement.yaml
root_links_before=$(ip -o link show | awk -F': ' '{print $2}' | sort)

# check_gone TAG PIDS...: nothing of test bed TAG is left.
check_gone() {
  local tag=$1 pid
  shift
  ! ip netns list | grep -q "^mocam-$tag-" || fail "namespaces of $tag are left: $(ip netns list | grep "^mocam-$tag-")"
  [[ ! -e /run/mocam-testbed/$tag ]] || fail "the state of $tag is left"
  for pid in "$@"; do
    # A live PID that is not ours any more would have another command line.
    if kill -0 "$pid" 2>/dev/null && grep -qaE 'mocam|sleep|fastdds' "/proc/$pid/cmdline"; then
      fail "process $pid of $tag is alive: $(tr '\0' ' ' <"/proc/$pid/cmdline")"
    fi
  done
  [[ $(ip -o link show | awk -F': ' '{print $2}' | sort) == "$root_links_before" ]] ||
    fail "the root namespace's interfaces changed"
}

# 1. Interrupted.
tag=it$$a
# Job control on: a background job of a script otherwise starts with SIGINT ignored (POSIX), and
# an ignored signal cannot be trapped; with it the job runs as if started at a terminal.
set -m
"$RUN_ACROSS" "$scenario" --placement "$placement" --out "$WORK/run1" --discovery multicast \
  --mode lockstep --no-plot --domain "$MOCAM_DOMAIN_ID" --tag "$tag" >"$WORK/run1.log" 2>&1 &
runner=$!
set +m
deadline=$((SECONDS + 90))
until grep -q "all ready; start" "$WORK/run1/logs/coordinator.log" 2>/dev/null; do
  kill -0 "$runner" 2>/dev/null || { cat "$WORK/run1.log"; fail "run 1 ended before it started"; }
  ((SECONDS < deadline)) || fail "run 1 did not start within 90 s"
  sleep 0.1
done
mapfile -t pids < <("$TESTBED" pids "$tag")
((${#pids[@]} >= 5)) || fail "expected at least 5 processes on the hosts (3 holders, coordinator, recorder, 2 agents), saw ${#pids[@]}"
echo "run 1 started, ${#pids[@]} processes on the hosts; SIGINT to run_across.sh"
kill -INT "$runner"
set +e; wait "$runner"; status=$?; set -e
((status == 130)) || { cat "$WORK/run1.log"; fail "run 1: status $status, expected 130"; }
check_gone "$tag" "${pids[@]}"
echo "run 1: interrupted, status 130, everything removed"

# 2. Failing (time limit).
tag=it$$b
set +e
"$RUN_ACROSS" "$scenario" --placement "$placement" --out "$WORK/run2" --discovery peers \
  --mode lockstep --no-plot --domain "$MOCAM_DOMAIN_ID" --tag "$tag" --timeout 3 >"$WORK/run2.log" 2>&1
status=$?
set -e
((status == 1)) || { cat "$WORK/run2.log"; fail "run 2: status $status, expected 1"; }
grep -q "still runs after 3 s" "$WORK/run2.log" || { cat "$WORK/run2.log"; fail "run 2: no time-limit message"; }
check_gone "$tag"
echo "run 2: failed by its time limit, status 1, everything removed"
echo "PASS"
