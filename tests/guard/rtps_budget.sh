#!/usr/bin/env bash
# Guard: RTPS messages per robot per control period on the real-time path (the budget's
# derivation is in tests/guard/CMakeLists.txt). A 16-robot real-time team (`mocam run`, η = 0,
# 20 Hz) runs in a network namespace of its own with only `lo`, every participant on UDP over
# 127.0.0.1 alone (the `local` profile without its shared-memory transport, through
# MOCAM_DDS_PROFILES_DIR, and data-sharing off, so that every message is on the wire; not
# MOCAM_DDS_DROP_PERCENT=0: with Fast DDS's test transport 4 participants discovered each
# other, 6 and 18 did not);
# rtps_count.py captures what is sent on `lo` and rtps_budget.py judges it. Counts, not times: a
# slow or fast machine changes how many periods run, not how many messages each period costs.
#
#   rtps_budget.sh SCENARIO ROBOTS BUDGET
#
# SCENARIO: a real-time team of ROBOTS robots; BUDGET: the most RTPS messages per robot per
# control period. Environment: MOCAM (the binary), MOCAM_DOMAIN_ID,
# MOCAM_GUARD_OUT (figures; default a temporary directory). Needs root or unprivileged user
# namespaces (unshare -rn); without either it exits 77 (skipped).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
scenario=$1 robots=$2 budget=$3
: "${MOCAM:?MOCAM must name the mocam binary}"
[[ -f $scenario ]] || { echo "rtps_budget.sh: no scenario file '$scenario'" >&2; exit 2; }

if [[ -z ${MOCAM_GUARD_IN_NETNS:-} ]]; then
  if ((EUID == 0)); then
    exec unshare -n env MOCAM_GUARD_IN_NETNS=1 "$0" "$@"
  elif unshare -rn true 2>/dev/null; then
    exec unshare -rn env MOCAM_GUARD_IN_NETNS=1 "$0" "$@"
  fi
  echo "rtps_budget.sh: needs root or unprivileged user namespaces: skipped" >&2
  exit 77
fi

# Inside the namespace: nothing but lo, so no participant can reach another interface.
ip link set lo up
n_if=$(ip -o link show | awk -F': ' '$2 != "lo"' | wc -l)
((n_if == 0)) || { echo "rtps_budget.sh: the namespace has interfaces besides lo" >&2; exit 2; }

work=$(mktemp -d /tmp/mocam-guard.XXXXXX)
out=${MOCAM_GUARD_OUT:-$work}
mkdir -p "$out"
sniffer=""
cleanup() {
  if [[ -n $sniffer ]]; then kill -TERM "$sniffer" 2>/dev/null || true; wait "$sniffer" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT

# The profiles, the local one without shared memory.
mkdir -p "$work/profiles"
cp "$here/../../deploy/profiles/"*.xml "$work/profiles/"
sed -i '/<userTransports>/,/<\/userTransports>/{/mocam\.local\.shm/d}' "$work/profiles/local.xml"
transports=$(sed -n '/<userTransports>/,/<\/userTransports>/p' "$work/profiles/local.xml")
if [[ $transports != *mocam.local.udp* || $transports == *shm* ]]; then
  echo "rtps_budget.sh: could not make the local profile UDP only" >&2
  exit 2
fi

python3 "$here/rtps_count.py" "$work/capture.json" "$work/sniffer-ready" &
sniffer=$!
for _ in $(seq 100); do [[ -e $work/sniffer-ready ]] && break; sleep 0.05; done
[[ -e $work/sniffer-ready ]] || { echo "rtps_budget.sh: the capture did not start" >&2; exit 2; }

status=0
env -u MOCAM_DDS_PROFILE -u MOCAM_DDS_PEERS -u ROS_DISCOVERY_SERVER -u MOCAM_DISCOVERY_SERVER \
  -u MOCAM_DDS_INTERFACE -u MOCAM_DDS_DROP_PERCENT MOCAM_DDS_DATA_SHARING=off \
  MOCAM_DDS_PROFILES_DIR="$work/profiles" \
  timeout 150 "$MOCAM" run "$scenario" --mode realtime --profile local \
  --domain "${MOCAM_DOMAIN_ID:-215}" --out "$work/run" >"$out/run.log" 2>&1 || status=$?
kill -TERM "$sniffer"
wait "$sniffer" || true
sniffer=""
# The team need not converge within its t_max (exit 1 then); it must have run: started, and
# every process present to the end (rtps_budget.py also refuses a capture without a run).
grep -q "all ready; start" "$out/run.log" ||
  { echo "rtps_budget.sh: the team never started (mocam run exit $status); log in $out/run.log" >&2; tail -n 20 "$out/run.log" >&2; exit 2; }
python3 "$here/rtps_budget.py" "$work/capture.json" --robots "$robots" --budget "$budget" \
  --json "$out/rtps_budget.json"
