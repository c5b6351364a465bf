#!/usr/bin/env bash
# `mocam run`: the launcher starts the coordinator, the recorder and one agent per robot as
# separate processes, and the lock-step result equals `mocam simulate`; afterwards no process of
# the run is left (the launcher reaps every child) and no /dev/shm file (lib.sh checks).
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
scenario=$1
start launcher "$MOCAM" run "$scenario" --out "$WORK/run" --domain "$MOCAM_DOMAIN_ID"
wait_for launcher 300
((STATUS == 0)) || fail "mocam run exited with $STATUS"
grep -E "exit status|exit 0" "$WORK/launcher.log"
"$MOCAM" simulate "$scenario" --out "$WORK/sim" --no-plot --quiet >/dev/null
"$MOCAM_TRACE_COMPARE" "$WORK/run/trace.csv" "$WORK/sim/trace.csv" --tolerance 1e-9 ||
  fail "the trace of mocam run differs from mocam simulate"
for f in paths.png lyapunov.png summary.json scenario.yaml; do
  [[ -s $WORK/run/$f ]] || fail "mocam run did not leave $f"
done
# No process of this run may be left: none has our output directory on its command line.
if pgrep -f -- "--out $WORK/run" >/dev/null; then
  fail "a process of the run is still alive: $(pgrep -af -- "--out $WORK/run")"
fi
echo "PASS"
