#!/usr/bin/env bash
# `mocam run` refuses a scenario the coordinator would refuse: exit 2, the coordinator's message,
# and no process started (no output directory, no fork or exec under strace).
#
#   run_refusal.sh MOCAM SCENARIO CASE
#     dopri5_lockstep        the scenario with `method: dopri5`, --mode lockstep
#     dopri5_scenario_mode   the same without --mode: lock-step from the scenario's run block
#     at_infinity            the scenario as it is, whose first shadower is at infinity with
#                            focal_direction [1, 0] (docs/MATH.md G: simulate only)
set -euo pipefail
mocam=$1 scenario=$2 case=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

if [[ $case == at_infinity ]]; then
  file=$scenario
  pattern='shadowers\[0\]\.focal_direction = \(1, 0\): a shadower at infinity \(docs/MATH\.md G\) runs in mocam simulate only'
  args=()
else
  grep -q '^  method: rk4$' "$scenario" || fail "$scenario has no '  method: rk4' line"
  if grep -qE '^ *mode: *realtime' "$scenario"; then fail "$scenario runs in real time"; fi
  sed 's/^  method: rk4$/  method: dopri5/' "$scenario" >"$work/dopri5.yaml"
  file=$work/dopri5.yaml
  pattern='dopri5\.yaml: integration\.method = dopri5: a lock-step run integrates with the fixed-step rk4'
  case $case in
    dopri5_lockstep) args=(--mode lockstep) ;;
    dopri5_scenario_mode) args=() ;;
    *) fail "unknown case $case" ;;
  esac
fi

# Under strace when it works: the run may exec only itself and fork nothing. The control (a
# shell that starts a child) shows the same tracing would see a process start.
tracer=()
if strace -f -qq -o /dev/null true 2>/dev/null; then
  tracer=(strace -f -qq -e trace=execve,fork,vfork,clone,clone3 -o "$work/strace")
  "${tracer[@]}" sh -c '/bin/true; /bin/true'
  grep -qE '^[0-9]+ +(clone|clone3|fork|vfork)\(' "$work/strace" ||
    fail "control: strace saw no process start of sh -c"
else
  echo "note: strace unavailable (or ptrace denied): checking the status, message and out dir"
fi

set +e
"${tracer[@]}" "$mocam" run "$file" --out "$work/out" ${args[@]+"${args[@]}"} >"$work/run.out" 2>"$work/run.err"
status=$?
set -e
cat "$work/run.out" "$work/run.err"
((status == 2)) || fail "mocam run exited with $status, not 2"
# Each process prefixes its log lines with its own name ("[mocam run] ", "[coordinator] ").
prefix='^(mocam: |\[[^]]*\] )'
grep -qE "${prefix}error: .*$pattern" "$work/run.err" || fail "no message matching '$pattern'"
[[ ! -e $work/out ]] || fail "mocam run created its output directory"
[[ ! -s $work/run.out ]] || fail "mocam run printed on stdout (the launch line?)"
if ((${#tracer[@]})); then
  execs=$(grep -cE '^[0-9]+ +execve\(' "$work/strace" || true)
  ((execs == 1)) || fail "mocam run made $execs execve calls (only its own expected)"
  if grep -E '^[0-9]+ +(clone|clone3|fork|vfork)\(' "$work/strace"; then
    fail "mocam run started a process or thread before refusing"
  fi
fi

# The same message as the coordinator's own, which refuses before it joins DDS.
if "$mocam" coordinator --help >/dev/null 2>&1; then
  set +e
  "$mocam" coordinator "$file" ${args[@]+"${args[@]}"} >"$work/coordinator.out" 2>"$work/coordinator.err"
  status=$?
  set -e
  ((status == 2)) || fail "mocam coordinator exited with $status, not 2"
  diff <(sed -E "s/$prefix//" "$work/coordinator.err") <(sed -E "s/$prefix//" "$work/run.err") ||
    fail "mocam run's message differs from the coordinator's"
fi
echo "$case: exit 2, the coordinator's message, nothing started"
