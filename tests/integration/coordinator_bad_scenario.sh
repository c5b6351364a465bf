#!/usr/bin/env bash
# `mocam coordinator` given a bad scenario: exit 2 with a message naming the file (and the line
# and field where there is one), before it joins DDS, so nothing is published.
#
#   coordinator_bad_scenario.sh SCENARIO   (a valid scenario the bad ones are made from)
#
# The bad files: a missing file, a misspelt key (`shadowes:`), a negative t_max, and a scenario
# valid for `mocam simulate` but not for a lock-step run (dopri5). "Nothing published" is checked
# under strace: the coordinator opens no socket and no /dev/shm file (a DDS participant opens
# both; the same check on the valid scenario is the control that shows it would see one).
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
scenario=$1

grep -q '^  t_max: ' "$scenario" && grep -q '^  method: rk4$' "$scenario" &&
  grep -q '^shadowees:$' "$scenario" ||
  fail "$scenario has no 'shadowees:', '  t_max:' or '  method: rk4' line to alter"
sed 's/^shadowees:$/shadowes:/' "$scenario" >"$WORK/misspelt-key.yaml"
sed 's/^  t_max: .*/  t_max: -5/' "$scenario" >"$WORK/negative-t-max.yaml"
sed 's/^  method: rk4$/  method: dopri5/' "$scenario" >"$WORK/dopri5.yaml"

tracer=()
if command -v strace >/dev/null && strace -f -qq -o /dev/null true 2>/dev/null; then
  tracer=(strace -f -qq -e trace=socket,openat)
else
  echo "note: strace unavailable (or ptrace denied): checking the exit status and message only"
fi

# bad NAME FILE PATTERN [coordinator options...]: the coordinator must exit 2 at once, its
# message match PATTERN, and (under strace) it must open no socket and no /dev/shm file.
bad() {
  local name=$1 file=$2 pattern=$3; shift 3
  local t0=$SECONDS status
  set +e
  if ((${#tracer[@]})); then
    "${tracer[@]}" -o "$WORK/$name.strace" "$MOCAM" coordinator "$file" "$@" >"$WORK/$name.log" 2>&1
  else
    "$MOCAM" coordinator "$file" "$@" >"$WORK/$name.log" 2>&1
  fi
  status=$?
  set -e
  cat "$WORK/$name.log"
  ((status == 2)) || fail "$name: the coordinator exited with $status, not 2"
  ((SECONDS - t0 <= 10)) || fail "$name: the coordinator took $((SECONDS - t0)) s to refuse it"
  grep -qE "$pattern" "$WORK/$name.log" || fail "$name: no message matching '$pattern'"
  grep -q "published scenario" "$WORK/$name.log" && fail "$name: the coordinator published"
  if ((${#tracer[@]})); then
    if grep -E 'socket\(|/dev/shm/' "$WORK/$name.strace"; then
      fail "$name: the coordinator opened a socket or a /dev/shm file before refusing"
    fi
  fi
  echo "$name: exit 2, nothing published"
}

bad missing_file "$WORK/absent.yaml" "absent\.yaml: cannot open the scenario file"
bad misspelt_key "$WORK/misspelt-key.yaml" "misspelt-key\.yaml:[0-9]+:[0-9]+: shadowes: unknown key"
bad negative_t_max "$WORK/negative-t-max.yaml" \
  "negative-t-max\.yaml:[0-9]+:[0-9]+: integration\.t_max = -5: must be > 0"
bad dopri5_lockstep "$WORK/dopri5.yaml" "dopri5\.yaml: integration\.method = dopri5: a lock-step" \
  --mode lockstep

# The control: the valid scenario makes a participant, which the trace shows (a ready check that
# fails at once; no robot runs).
if ((${#tracer[@]})); then
  set +e
  "${tracer[@]}" -o "$WORK/valid.strace" "$MOCAM" coordinator "$scenario" --no-recorder \
    --ready-timeout 1 --adopt-wait-ms 0 >"$WORK/valid.log" 2>&1
  status=$?
  set -e
  ((status == 1)) || fail "the valid scenario's coordinator exited with $status, not 1"
  grep -q "published scenario" "$WORK/valid.log" || fail "the valid scenario was not published"
  grep -qE 'socket\(' "$WORK/valid.strace" && grep -q '/dev/shm/' "$WORK/valid.strace" ||
    fail "the trace of a coordinator that joined DDS shows no socket or /dev/shm file"
  echo "control: the valid scenario's coordinator opened sockets and /dev/shm files"
fi
echo "PASS"
