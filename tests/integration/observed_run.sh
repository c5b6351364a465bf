#!/usr/bin/env bash
# An observed shadowee (docs/ROBOTS.md, `plant: observed`): a prey mocam never commands, moved on
# a prescribed path by its stand-in `mocam robot`, chased by a simulated hunter, all from one
# command: `mocam run SCENARIO --fleet FLEET --simulate-robots`.
#
#   observed_run.sh SCENARIO FLEET PREY HUNTER [mocam run options...]
#
# Checked: the prey's agent reads the configured pose and never commands (no command topic; the
# stand-in receives none); the run converges on capture alone (the coordinator announces the
# observed prey: summary `observed` true, L_monotone null); the recorded prey moved as the path
# says (PATH_CHECK: circle CX CY R — every recorded position within 0.05 m of the circle — or
# moved D — it travelled at least D m); the hunter held its camouflage constraint line
# (max_ccl_deviation below CCL_TOLERANCE, default 0.05 m) and commanded within its max_speed.
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
scenario=$1; fleet=$2; prey=$3; hunter=$4; shift 4

start run "$MOCAM" run "$scenario" --fleet "$fleet" --simulate-robots --out "$WORK/run" "$@"
wait_for run 180
run_status=$STATUS
grep -h "^\[agent $prey\] plant observed for $prey " "$WORK/run.log" ||
  fail "agent $prey does not read its fleet pose as an observed robot"
grep -h "^\[robot $prey\] " "$WORK/run.log" | head -3
grep -q "^\[robot $prey\] first command received" "$WORK/run.log" &&
  fail "the observed robot $prey received a command"
grep -q "^\[robot $prey\] last command: none (an observed" "$WORK/run.log" ||
  fail "robot $prey did not report that it took no command"
grep -h "done:" "$WORK/run.log" || true
((run_status == 0)) || fail "mocam run exited with $run_status"

python3 - "$WORK/run" "$prey" "$hunter" "${CCL_TOLERANCE:-0.05}" "${PATH_CHECK:-}" <<'PY' ||
import csv, json, math, sys
out, prey, hunter, tol, path = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), sys.argv[5].split()
s = json.load(open(out + "/summary.json"))
robots = {r["id"]: r for r in s["robots"]}
def need(ok, what):
    if not ok:
        sys.exit("observed_run: " + what)
need(s["converged"], "not converged: " + str(s["stop_reason"]))
need(robots[prey]["observed"] is True, "summary: %s not observed" % prey)
need(s["L_monotone"] is None, "summary: L_monotone is %r, not null" % s["L_monotone"])
need(robots[hunter]["capture_time"] is not None, "summary: %s captured nothing" % hunter)
dev = robots[hunter]["max_ccl_deviation"]
need(dev < tol, "%s's max CCL deviation %.4g m is not below %g m" % (hunter, dev, tol))
limit = robots[hunter]["max_speed"]
need(limit is None or robots[hunter]["max_commanded_speed"] <= limit * (1 + 1e-9),
     "%s commanded %.4g m/s above its limit" % (hunter, robots[hunter]["max_commanded_speed"]))
rows = list(csv.DictReader(open(out + "/trace.csv")))
pts = [(float(r[prey + ".x"]), float(r[prey + ".y"])) for r in rows]
travel = sum(math.dist(a, b) for a, b in zip(pts, pts[1:]))
print("observed_run: %d rows, prey travelled %.2f m, hunter max CCL deviation %.3g m, captured at t = %s s, max commanded %.3g m/s"
      % (len(rows), travel, dev, robots[hunter]["capture_time"], robots[hunter]["max_commanded_speed"]))
if path and path[0] == "circle":
    cx, cy, rad = map(float, path[1:4])
    worst = max(abs(math.hypot(x - cx, y - cy) - rad) for x, y in pts)
    need(worst < 0.05, "the prey left its circle by %.3g m" % worst)
elif path and path[0] == "moved":
    need(travel >= float(path[1]), "the prey travelled only %.2f m" % travel)
PY
  fail "the recorded run does not show the chase of an observed prey"
echo "PASS"
