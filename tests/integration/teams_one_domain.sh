#!/usr/bin/env bash
# Teams (docs/DDS.md, "Teams"): four `mocam run` at once on ONE domain, each in the private team
# `mocam run` gives its processes: two of the same scenario, and two of other scenarios with the
# same robot ids (prey, hunter), so that every robot topic name is in use by four runs at once.
#
#   teams_one_domain.sh SCENARIO OTHER_SCENARIO THIRD_SCENARIO
#
# Checked for each run: it exits 0 and converges; its run id is its own (no coordinator adopted
# another's run, no agent rejoined one: what two runs in one team do); every agent took its own
# coordinator's scenario and run id; its lock-step trace equals its own `mocam simulate` (1e-9); no process
# reports a sample rejected as wrong_run (another run's sample), and every coordinator, recorder
# and agent reports its admission counts, so that the check cannot pass on missing lines; the four
# teams are distinct. Short scenarios (RK4 h = 0.05 s): about 30 s on two cores.
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
(($# == 3)) || fail "usage: teams_one_domain.sh SCENARIO OTHER_SCENARIO THIRD_SCENARIO"
scenarios=("$1" "$1" "$2" "$3")
unset MOCAM_TEAM

for i in 0 1 2 3; do
  start "run$i" "$MOCAM" run "${scenarios[$i]}" --out "$WORK/run$i" --domain "$MOCAM_DOMAIN_ID"
done
for i in 0 1 2 3; do
  wait_for "run$i" 300
  ((STATUS == 0)) || fail "run $i (${scenarios[$i]}) exited with $STATUS"
done

declare -A teams=() run_ids=()
for i in 0 1 2 3; do
  log=$WORK/run$i.log
  scenario=${scenarios[$i]}
  team=$(sed -nE 's/^\[mocam run\] .*, team ([^ ]+) \(private to this run\).*/\1/p' "$log")
  [[ -n $team ]] || fail "run $i does not say its private team"
  [[ -z ${teams[$team]:-} ]] || fail "runs ${teams[$team]} and $i share the team $team"
  teams[$team]=$i
  name=$(sed -nE 's/^name: *([^ ]+)$/\1/p' "$scenario")
  [[ $team == "$name-"* ]] || fail "run $i: team $team is not derived from scenario $name"
  published=$(sed -nE "s/^\[coordinator\] published scenario ([^ ]+) \(run ([0-9]+),.*\) in team ([^ ,]+),.*/\1 \3 \2/p" "$log")
  [[ $published == "$name $team "* ]] ||
    fail "run $i: its coordinator published '$published', not $name in team $team"
  run_id=${published##* }
  [[ -z ${run_ids[$run_id]:-} ]] || fail "runs ${run_ids[$run_id]} and $i are one run $run_id"
  run_ids[$run_id]=$i
  # What crosstalk looks like: a coordinator adopting, agents rejoining, another run's run.
  if grep -E "adopted run|the run is under way: rejoining" "$log"; then
    fail "run $i: its processes joined another run"
  fi
  for id in $(robot_ids "$scenario"); do
    grep -qE "^\[agent $id\] joined domain $MOCAM_DOMAIN_ID \(local profile\), team $team;" "$log" ||
      fail "run $i: agent $id did not join team $team on domain $MOCAM_DOMAIN_ID"
    grep -qE "^\[agent $id\] scenario $name, run $run_id: " "$log" ||
      fail "run $i: agent $id did not take its own run $name/$run_id: $(grep "^\[agent $id\] scenario" "$log")"
    grep -qE "^\[agent $id\] admitted [0-9]+ peer samples" "$log" ||
      fail "run $i: agent $id reports no admission counts"
  done
  for role in coordinator recorder; do
    grep -qE "^\[$role\] admitted [0-9]+ robot samples" "$log" ||
      fail "run $i: the $role reports no admission counts"
  done
  if grep -E "rejected [0-9]+ wrong_run" "$log"; then
    fail "run $i: a process rejected samples of another run (wrong_run)"
  fi
  grep -q '"converged": true' "$WORK/run$i/summary.json" || fail "run $i: summary: not converged"
  "$MOCAM" simulate "$scenario" --out "$WORK/sim$i" --no-plot --quiet >/dev/null
  "$MOCAM_TRACE_COMPARE" "$WORK/run$i/trace.csv" "$WORK/sim$i/trace.csv" --tolerance 1e-9 \
    >"$WORK/compare$i.log" 2>&1 ||
    fail "run $i ($name, team $team): the trace differs from its own mocam simulate"
  echo "run $i: $name, team $team, run $run_id: equals mocam simulate; $(grep -hE '^\[(coordinator|recorder|agent [a-z_]+)\] admitted' "$log" | tr '\n' ';')"
done
echo "PASS"
