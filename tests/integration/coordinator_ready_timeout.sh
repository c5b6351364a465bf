#!/usr/bin/env bash
# A robot whose agent never starts: the coordinator's ready check gives up after
# --ready-timeout, names the processes not ready (the missing robot's among them), stops the
# run (STOP, which every process that did start obeys) and exits 1; nothing ran, so no process
# reports success.
#
#   coordinator_ready_timeout.sh SCENARIO MISSING READY_TIMEOUT_S
#
# The coordinator first listens --adopt-wait-ms (default 5 s) for a run of the scenario under way,
# ending early only when every robot's agent has reported a status: with one missing it listens
# the whole 5 s, so its ready check ends about 5 + READY_TIMEOUT_S s after it started.
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
scenario=$1; missing=$2; ready_timeout=$3
readonly adopt_wait_s=5
robot_ids "$scenario" | grep -qxF "$missing" || fail "$missing is not a robot of $scenario"

started_at=$SECONDS
start coordinator "$MOCAM" coordinator "$scenario" --ready-timeout "$ready_timeout" \
  --adopt-wait-ms $((adopt_wait_s * 1000))
start recorder "$MOCAM" recorder --out "$WORK/run" --no-plot
present=()
for id in $(robot_ids "$scenario"); do
  [[ $id == "$missing" ]] && continue
  start "agent_$id" "$MOCAM" agent --id "$id"
  present+=("$id")
done

wait_for coordinator $((adopt_wait_s + ready_timeout + 30))
coordinator_status=$STATUS
elapsed=$((SECONDS - started_at))
cat "$WORK/coordinator.log"
((coordinator_status == 1)) || fail "the coordinator exited with $coordinator_status, not 1"
# The message names the missing robot's process. The processes that did start are named too
# when they wait for it: an agent is ready once it has matched its peers' state writers, the
# recorder once it has matched every robot's, so none of them can be ready without the missing
# robot. Every name listed must be a process of the run.
line=$(grep "error: not ready:" "$WORK/coordinator.log") ||
  fail "the coordinator did not say who was not ready"
listed=" ${line#*error: not ready: } "
[[ $listed == *" mocam/agent/$missing "* ]] ||
  fail "the coordinator's message does not name mocam/agent/$missing: $line"
for name in $listed; do
  [[ $name == mocam/recorder ]] && continue
  robot_ids "$scenario" | grep -qxF "${name#mocam/agent/}" ||
    fail "the coordinator named $name, not a process of the run"
done
grep -q "all ready" "$WORK/coordinator.log" && fail "the coordinator started the run"
((elapsed >= ready_timeout)) || fail "the coordinator gave up after $elapsed s < $ready_timeout s"
echo "the coordinator gave up after $elapsed s (ready timeout $ready_timeout s)"

# Everyone who started heard the STOP and ended, none with success.
wait_for recorder 30
((STATUS != 0)) || fail "the recorder exited 0 for a run that never started"
for id in "${present[@]}"; do
  wait_for "agent_$id" 30
  ((STATUS != 0)) || fail "agent $id exited 0 for a run that never started"
  grep -q "run stopped: not ready: mocam/agent/$missing" "$WORK/agent_$id.log" ||
    fail "agent $id did not log the coordinator's STOP"
done
[[ ! -e $WORK/run/trace.csv ]] || [[ $(wc -l <"$WORK/run/trace.csv") -le 1 ]] ||
  fail "the recorder recorded rows of a run that never started"
echo "PASS"
