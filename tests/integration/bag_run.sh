#!/usr/bin/env bash
# The bags of a lock-step `mocam run` (docs/OUTPUTS.md, "The bag"):
#  * the run's own bag DIR/bag holds every robot's committed states without a gap, each trace
#    row's positions to the bit, the scenario, run control and process status; mocam's reader
#    (mocam_bag_check) and the independent reader tests/ros2/read_bag.js decode every message;
#  * `mocam record`, started by hand once the run is going, records it and ends on its DONE;
#  * a second `mocam record`, started before the run and killed with SIGKILL mid-run, leaves a
#    bag that opens with at least the messages its last metadata.yaml (rewritten at every
#    commit) counted.
#
#   bag_run.sh SCENARIO
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
scenario=$1
: "${MOCAM_BAG_CHECK:?path of mocam_bag_check}"

# A team named here: `mocam record` must be in the run's team (docs/DDS.md, "Teams").
team="bag-run-$$"
start killed "$MOCAM" record --out "$WORK/killed" --team "$team"
start launcher "$MOCAM" run "$scenario" --out "$WORK/run" --team "$team"
# metadata_count BAG: the message count of BAG's metadata.yaml (0 if none yet).
metadata_count() {
  awk '/^  message_count:/ { print $2; exit }' "$1/metadata.yaml" 2>/dev/null || true
}
deadline=$((SECONDS + 30))
# 200 messages: the scenario, a few statuses and some of both robots' states.
until (($(metadata_count "$WORK/killed" || echo 0) + 0 >= 200)); do
  ((SECONDS < deadline)) || fail "the killed recorder committed no 200 messages within 30 s"
  sleep 0.1
done
committed=$(metadata_count "$WORK/killed")
kill_hard killed
kill -0 "$(pid_of launcher)" 2>/dev/null || fail "the run was over before the recorder was killed"
wait_for killed 10
echo "killed mocam record after a commit of $committed messages"
wait_log launcher "progress: t = " 60  # the run is going
kill -0 "$(pid_of launcher)" 2>/dev/null || fail "the run was over before mocam record started"
start late "$MOCAM" record --out "$WORK/late" --team "$team"

wait_for launcher 120
((STATUS == 0)) || fail "mocam run exited with $STATUS"
wait_for late 30
((STATUS == 0)) || fail "mocam record exited with $STATUS"
grep -q "DONE of run" "$WORK/late.log" || fail "mocam record did not end on the run's DONE"

robots=()
for id in $(robot_ids "$scenario"); do robots+=(--expect "/mocam/robot/$id/state=mocam/msg/RobotState"); done
common=(--expect /mocam/scenario=mocam/msg/Scenario --expect /mocam/run_control=mocam/msg/RunControl
        --expect /mocam/process_status=mocam/msg/ProcessStatus "${robots[@]}")
"$MOCAM_BAG_CHECK" "$WORK/run/bag" --lockstep --trace "$WORK/run/trace.csv" "${common[@]}" |
  tee "$WORK/check_run.txt" || fail "the run's bag"
"$MOCAM_BAG_CHECK" "$WORK/late" "${common[@]}" || fail "mocam record's bag"
"$MOCAM_BAG_CHECK" "$WORK/killed" "${robots[@]}" | tee "$WORK/check_killed.txt" ||
  fail "the killed recorder's bag"
found=$(awk '/messages, .* topics/ { print $2; exit }' "$WORK/check_killed.txt")
((found >= committed)) || fail "the killed recorder's bag holds $found messages, its last commit $committed"

# The independent reader. The killed bag's last commits may still be in its WAL, which sql.js
# does not read: SQLite folds them in first (what any SQLite client opening it does).
python3 -c 'import sqlite3, sys; sqlite3.connect(sys.argv[1]).execute("PRAGMA wal_checkpoint(TRUNCATE)")' \
  "$WORK/killed/killed_0.db3"
# (Its output goes to a file: through a pipe node may cut it short at exit.)
for bag in "$WORK/killed" "$WORK/run/bag"; do
  node "$here/../ros2/read_bag.js" "$bag" >"$WORK/read_bag.json" || fail "read_bag.js on $bag"
  python3 - "$WORK/read_bag.json" "$bag" <<'PY' || fail "read_bag.js on $bag"
import json, sys
d = json.load(open(sys.argv[1]))
bad = [m for m in d["messages"] if m.get("data") is None]
assert not bad, f"{len(bad)} messages not decoded: {bad[0].get('error')}"
assert len(d["messages"]) == d["message_count"] > 0, f"{d['message_count']} messages"
states = [m for m in d["messages"] if m["topic"].endswith("/state")]
assert states and all("x" in m["data"] and "step" in m["data"] for m in states)
print(f"read_bag.js: {sys.argv[2]}: {d['message_count']} messages decoded, {len(states)} states")
PY
done
# read_bag.json: the run's bag, the last one read above.
want=$(awk '/messages, .* topics/ { print $2; exit }' "$WORK/check_run.txt")
got=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["message_count"])' \
  "$WORK/read_bag.json")
((got == want)) || fail "read_bag.js counts $got messages in the run's bag, mocam $want"
echo "PASS"
