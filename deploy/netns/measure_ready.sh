#!/usr/bin/env bash
# Time to ready across hosts, repeated: RUNS short runs of a scenario on a fresh test bed each,
# with the discovery mode MODE, and the coordinator's "ready check passed after N ms" of each.
# The scenario's t_max is cut to 0.5 s (discovery is what is measured, not the run). Root only.
#
#   measure_ready.sh MODE RUNS [SCENARIO PLACEMENT]
#
# MODE: multicast | peers | server (run_across.sh --discovery). Prints one line per run and a
# summary line: min / median / max and how many runs took over 1.5 s (a missed discovery reply
# is repaired only by the next periodic announcement, 1 s later with the lan and
# discovery-server profiles). MOCAM: the mocam binary. Results: docs/TESTBED.md.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
mode=${1:?MODE: multicast, peers or server}
runs=${2:?RUNS: how many runs}
scenario=${3:-$here/../scenarios/paper-scenario-1.yaml}
placement=${4:-$here/paper-scenario-1.placement.yaml}
[[ $runs =~ ^[1-9][0-9]{0,2}$ ]] || { echo "measure_ready: RUNS must be 1..999" >&2; exit 2; }
work=$(mktemp -d "${TMPDIR:-/tmp}/mocam-ready.XXXXXX")
trap 'rm -rf "$work"' EXIT
# The same scenario, stopped after 0.5 s of scenario time.
sed -E 's/^(  t_max:).*/\1 0.5/' "$scenario" >"$work/scenario.yaml"
grep -q '^  t_max: 0.5$' "$work/scenario.yaml" || { echo "measure_ready: no t_max in $scenario" >&2; exit 2; }
values=()
for ((i = 1; i <= runs; i++)); do
  set +e
  "$here/run_across.sh" "$work/scenario.yaml" --placement "$placement" --out "$work/run$i" \
    --discovery "$mode" --mode lockstep --no-plot --timeout 120 >"$work/run$i.log" 2>&1
  status=$?
  set -e
  ready=$(sed -n 's/^ready_ms=//p' "$work/run$i/testbed.env" 2>/dev/null || true)
  echo "run $i: ready after ${ready:-?} ms (run_across status $status)"
  [[ -n $ready ]] && values+=("$ready")
done
((${#values[@]})) || { echo "measure_ready: no run became ready" >&2; exit 1; }
mapfile -t sorted < <(printf '%s\n' "${values[@]}" | sort -n)
slow=0
for v in "${sorted[@]}"; do ((v > 1500)) && slow=$((slow + 1)); done
n=${#sorted[@]}
echo "SUMMARY discovery=$mode runs=$n ready_ms min=${sorted[0]} median=${sorted[$((n / 2))]} max=${sorted[$((n - 1))]} over_1500ms=$slow"
