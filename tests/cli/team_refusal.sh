#!/usr/bin/env bash
# A bad team name (docs/DDS.md, "Teams") is refused with exit status 2 and a message naming the
# option or variable, the character and the rule, before anything joins DDS or starts: by
# `mocam run` (--team and MOCAM_TEAM; no output directory) and by a role (`mocam agent`).
#
#   team_refusal.sh MOCAM SCENARIO
set -euo pipefail
mocam=$1 scenario=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
unset MOCAM_TEAM

# expect_refusal PATTERN CMD...: CMD exits 2 and its stderr matches PATTERN.
expect_refusal() {
  local pattern=$1; shift
  set +e; "$@" >"$work/out" 2>"$work/err"; local status=$?; set -e
  ((status == 2)) || fail "$* exited with $status, not 2: $(cat "$work/err")"
  grep -qE "$pattern" "$work/err" || fail "$*: no '$pattern' in: $(cat "$work/err")"
  cat "$work/err"
}

wildcard="is a DDS partition wildcard or escape; it would match other teams' partitions"
expect_refusal "^--team: '\*' \(character 4\) $wildcard" \
  "$mocam" run "$scenario" --out "$work/run" --team 'lab*'
expect_refusal "MOCAM_TEAM='lab\[1\]': '\[' \(character 4\) $wildcard" \
  env MOCAM_TEAM='lab[1]' "$mocam" run "$scenario" --out "$work/run"
[[ ! -e $work/run ]] || fail "mocam run created its output directory"
expect_refusal "^--team: only printable ASCII characters other than space are allowed, not byte 32" \
  "$mocam" agent --id prey --team 'two words'
expect_refusal "MOCAM_TEAM='.{65}': a team name has at most 64 characters, this one 65" \
  env MOCAM_TEAM="$(printf 'a%.0s' $(seq 65))" "$mocam" agent --id prey
echo "PASS"
