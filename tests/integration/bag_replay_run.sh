#!/usr/bin/env bash
# A run's bag reproduces the run (docs/OUTPUTS.md, "Rebuilding a run from its bag"; docs/DDS.md,
# "mocam replay"): `mocam run` of SCENARIO cut to T_MAX seconds writes DIR/bag; then
#  1. `mocam summary DIR/bag` rebuilds trace.csv, summary.json and scenario.yaml equal byte for
#     byte to the live ones (EXPECT_SUMMARY_EQUAL=0: the trace rows counted only, for a run
#     whose recording ended on wall-clock time, docs/OUTPUTS.md);
#     `mocam plot DIR/bag --out DIR2` rebuilds the same trace and draws it;
#  2. `mocam replay DIR/bag` into a fresh `mocam recorder` reproduces the trace byte for byte
#     (REPLAY_EQUAL=0: the same number of rows within one).
#   bag_replay_run.sh SCENARIO T_MAX [mocam run options...]
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
scenario=$1; t_max=$2; shift 2

sed -E "s/^(\s*t_max:).*/\1 $t_max/" "$scenario" >"$WORK/scenario.yaml"
start run "$MOCAM" run "$WORK/scenario.yaml" --out "$WORK/run" "$@"
wait_for run 120
# Cut short, the run ends at t_max unconverged (status 1); its recorder's files are complete.
((STATUS == 0 || STATUS == 1)) || { cat "$WORK/run.log"; fail "mocam run exited with $STATUS"; }
grep -E '"stop_reason": "(t_max|converged)' "$WORK/run/summary.json" ||
  fail "the run's recorder did not record it to its end"
[[ -d $WORK/run/bag ]] || fail "the run left no bag in its directory"
"$MOCAM" bag info "$WORK/run/bag"

# 1. The files rebuilt from the bag.
"$MOCAM" summary "$WORK/run/bag" --out "$WORK/rebuilt" --no-plot 2>&1 | tee "$WORK/summary.log"
live_rows=$(($(wc -l <"$WORK/run/trace.csv") - 1))
((live_rows > 2)) || fail "the live trace has $live_rows rows"
if [[ ${EXPECT_SUMMARY_EQUAL:-1} == 1 ]]; then
  for f in trace.csv summary.json scenario.yaml; do
    cmp "$WORK/run/$f" "$WORK/rebuilt/$f" || fail "$f rebuilt from the bag differs from the run's"
  done
else
  rebuilt_rows=$(($(wc -l <"$WORK/rebuilt/trace.csv") - 1))
  echo "live $live_rows rows, rebuilt $rebuilt_rows"
  ((rebuilt_rows >= live_rows - 1 && rebuilt_rows <= live_rows + 1)) ||
    fail "rebuilt trace has $rebuilt_rows rows, the live one $live_rows"
fi

# mocam plot BAG: the same run rebuilt, then drawn (status 1 only where gnuplot is missing).
set +e; "$MOCAM" plot "$WORK/run/bag" --out "$WORK/plotted"; plot_status=$?; set -e
if command -v gnuplot >/dev/null; then
  ((plot_status == 0)) || fail "mocam plot of the bag exited with $plot_status"
  [[ -s $WORK/plotted/paths.png ]] || fail "mocam plot of the bag drew no paths.png"
else
  ((plot_status == 1)) || fail "mocam plot of the bag without gnuplot exited with $plot_status"
fi
cmp "$WORK/rebuilt/trace.csv" "$WORK/plotted/trace.csv" || fail "mocam plot rebuilt another trace"

# 2. The run replayed into a recorder: it needs the scenario first (transient local, kept by
# the replay), then START, the states and DONE, as a live run sends them.
start recorder "$MOCAM" recorder --out "$WORK/replayed" --no-plot --scenario-timeout 30
start replay "$MOCAM" replay "$WORK/run/bag" --rate "${REPLAY_RATE:-2}" --wait-for-readers 10
wait_for replay 120
((STATUS == 0)) || { cat "$WORK/replay.log"; fail "mocam replay exited with $STATUS"; }
wait_for recorder 60
cat "$WORK/replay.log" "$WORK/recorder.log"
[[ -s $WORK/replayed/trace.csv ]] || fail "the recorder of the replay wrote no trace"
if [[ ${REPLAY_EQUAL:-1} == 1 ]]; then
  cmp "$WORK/run/trace.csv" "$WORK/replayed/trace.csv" ||
    fail "the trace recorded from the replay differs from the run's"
else
  replayed_rows=$(($(wc -l <"$WORK/replayed/trace.csv") - 1))
  echo "live $live_rows rows, replayed $replayed_rows"
  ((replayed_rows >= live_rows - 1 && replayed_rows <= live_rows + 1)) ||
    fail "the replayed trace has $replayed_rows rows, the live one $live_rows"
fi
echo "bag_replay_run: $live_rows rows; rebuilt and replayed as the run"
