#!/usr/bin/env bash
# Discovery across hosts: paper scenario 1 in lock-step on three hosts of a network-namespace
# test bed (coordinator and recorder on h1 with the discovery server if any, prey on h2, hunter
# on h3), discovering each other by MODE:
#
#   discovery.sh multicast|peers|server
#
# The run must converge and its trace equal `mocam simulate` to 1e-9. Readiness is the
# coordinator's ready check (every process READY and every state reader matched); the test only
# waits for processes to exit. It prints one FIGURE line: the time to ready and the run's times.
here=$(cd "$(dirname "$0")" && pwd)
source "$here/netns_lib.sh"
mode=${1:?discovery mode: multicast, peers or server}
require_testbed
if [[ $mode == server ]]; then
  command -v fastdds >/dev/null || skip "no fastdds command (Debian package fastdds-tools)"
fi

scenario=$SCENARIOS/paper-scenario-1.yaml
set +e
"$RUN_ACROSS" "$scenario" --placement "$ROOT/deploy/netns/paper-scenario-1.placement.yaml" \
  --out "$WORK/run" --discovery "$mode" --mode lockstep --no-plot --domain "$MOCAM_DOMAIN_ID" \
  --timeout 400
status=$?
set -e
((status == 0)) || fail "run_across.sh exited with $status"
grep -q '"converged": true' "$WORK/run/summary.json" || fail "summary: not converged"
for f in trace.csv summary.json scenario.yaml; do
  [[ -s $WORK/run/$f ]] || fail "the recorder did not write $f"
done
# shellcheck disable=SC1091  # written by run_across.sh: ready_ms, coordinator_s, ...
source "$WORK/run/testbed.env"
[[ -z $shm_left ]] || fail "left in the hosts' /dev/shm: $shm_left"
grep -q "(lan profile)\|(discovery-server profile)" "$WORK/run/logs/agent_prey.log" ||
  fail "the agent did not say which profile it joined with"

"$MOCAM" simulate "$scenario" --out "$WORK/sim" --no-plot --quiet >/dev/null
"$MOCAM_TRACE_COMPARE" "$WORK/run/trace.csv" "$WORK/sim/trace.csv" --tolerance 1e-9 ||
  fail "the trace across hosts differs from mocam simulate"
# shellcheck disable=SC2154  # from testbed.env
echo "FIGURE discovery=$mode ready_ms=$ready_ms coordinator_s=$coordinator_s total_s=$total_s"
echo "PASS"
