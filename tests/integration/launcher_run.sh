#!/usr/bin/env bash
# `mocam run`: the launcher starts the coordinator, the recorder and one agent per robot as
# separate processes, and the lock-step result equals `mocam simulate`; afterwards no process of
# the run is left (the launcher reaps every child) and no /dev/shm file (lib.sh checks).
#
# The processes of the run are the launcher's descendants: recorded (PID and start time, so that
# a reused PID is not mistaken for one of them) every 0.1 s while it runs, and each must be gone
# once it has exited. Every one must have been seen (the coordinator, the recorder and one agent
# per robot), and no process may still have the run's `--domain N` on its command line.
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
scenario=$1

# start_time PID: the process's start time (field 22 of /proc/PID/stat); empty if it is gone.
start_time() {
  local stat
  stat=$(cat "/proc/$1/stat" 2>/dev/null) || return 0
  stat=${stat##*) }  # the fields after "pid (comm) ", whose comm may hold spaces
  local fields
  read -ra fields <<<"$stat"
  echo "${fields[19]}"
}
# descendants PID: every descendant of PID, one a line.
descendants() {
  local child
  for child in $(cat /proc/"$1"/task/*/children 2>/dev/null); do
    echo "$child"
    descendants "$child"
  done
}

start launcher "$MOCAM" run "$scenario" --out "$WORK/run" --domain "$MOCAM_DOMAIN_ID"
launcher_pid=$(pid_of launcher)
declare -A seen=()  # PID -> start time
declare -A cmdline=()
deadline=$((SECONDS + 300))
while kill -0 "$launcher_pid" 2>/dev/null; do
  ((SECONDS < deadline)) || fail "mocam run still running after 300 s"
  for pid in $(descendants "$launcher_pid"); do
    [[ -n ${seen[$pid]:-} ]] && continue
    t=$(start_time "$pid")
    [[ -z $t ]] && continue
    seen[$pid]=$t
    cmdline[$pid]=$(tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null || true)
  done
  sleep 0.1
done
set +e; wait "$launcher_pid"; STATUS=$?; set -e
((STATUS == 0)) || fail "mocam run exited with $STATUS"
grep -E "exit status|exit 0" "$WORK/launcher.log"
echo "the launcher's processes:"
for pid in "${!seen[@]}"; do echo "  $pid: ${cmdline[$pid]}"; done
all_cmdlines=$(printf '%s\n' "${cmdline[@]}")
for role in "coordinator " "recorder --out $WORK/run "; do  # the launcher's own arguments
  grep -qF -- "mocam $role" <<<"$all_cmdlines" || fail "no process of the launcher ran mocam $role"
done
for id in $(robot_ids "$scenario"); do
  grep -qF -- "mocam agent --id $id " <<<"$all_cmdlines" ||
    fail "no process of the launcher ran the agent of $id"
done

"$MOCAM" simulate "$scenario" --out "$WORK/sim" --no-plot --quiet >/dev/null
"$MOCAM_TRACE_COMPARE" "$WORK/run/trace.csv" "$WORK/sim/trace.csv" --tolerance 1e-9 ||
  fail "the trace of mocam run differs from mocam simulate"
for f in paths.png lyapunov.png summary.json scenario.yaml; do
  [[ -s $WORK/run/$f ]] || fail "mocam run did not leave $f"
done
# No process of this run may be left: none of the launcher's descendants, none on its domain.
for pid in "${!seen[@]}"; do
  [[ $(start_time "$pid") == "${seen[$pid]}" ]] &&
    fail "process $pid of the run is still alive: ${cmdline[$pid]}"
done
on_domain="--domain $MOCAM_DOMAIN_ID( |\$)"
if pgrep -f -- "$on_domain" >/dev/null; then
  fail "a process on the run's domain is still alive: $(pgrep -af -- "$on_domain")"
fi
echo "PASS"
