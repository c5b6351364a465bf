#!/usr/bin/env bash
# A recorded robot's odometry drives an observed shadowee (docs/ROBOTS.md, "Observed
# shadowees"; docs/DDS.md, "mocam replay"): a bag of nav_msgs/msg/Odometry of a robot driving the
# circle of centre (2, 6), radius 2 (mocam_odometry_bag), replayed with `mocam replay --loop yes`
# into `mocam run SCENARIO --fleet FLEET` whose prey is `plant: observed` on that topic (no
# stand-in). Checked as observed_run.sh checks a stand-in's run: the prey's agent reads the
# replayed pose, the run converges on capture, the prey observed and L_monotone null, the hunter
# captured it within its CCL tolerance and speed limit, and every recorded prey position lies
# on the bag's circle.
#   bag_observed_run.sh SCENARIO FLEET
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
: "${MOCAM_ODOMETRY_BAG:?path of mocam_odometry_bag}"
scenario=$1; fleet=$2

"$MOCAM_ODOMETRY_BAG" "$WORK/odom" /prey/odom world 2 6 2 0.3 60 50
"$MOCAM" bag info "$WORK/odom" | grep -F "/prey/odom | Type: nav_msgs/msg/Odometry | Count: 3001" ||
  fail "the odometry bag is not as written"
start replay "$MOCAM" replay "$WORK/odom" --loop yes
start run "$MOCAM" run "$scenario" --fleet "$fleet" --out "$WORK/run"
wait_for run 120
run_status=$STATUS
kill -TERM "$(pid_of replay)"
wait_for replay 30
((STATUS == 0)) || fail "mocam replay exited with $STATUS"
grep -h "^\[agent prey\] plant observed for prey " "$WORK/run.log" ||
  fail "agent prey does not read its fleet pose as an observed robot"
grep -h "done:" "$WORK/run.log" || true
((run_status == 0)) || fail "mocam run exited with $run_status"

python3 - "$WORK/run" <<'PY' || fail "the recorded run does not show the chase of the replayed prey"
import csv, json, math, sys
out = sys.argv[1]
s = json.load(open(out + "/summary.json"))
robots = {r["id"]: r for r in s["robots"]}
def need(ok, what):
    if not ok:
        sys.exit("bag_observed_run: " + what)
need(s["converged"], "not converged: " + str(s["stop_reason"]))
need(robots["prey"]["observed"] is True, "summary: prey not observed")
need(s["L_monotone"] is None, "summary: L_monotone is %r, not null" % s["L_monotone"])
need(robots["hunter"]["capture_time"] is not None, "summary: the hunter captured nothing")
dev = robots["hunter"]["max_ccl_deviation"]
need(dev < 0.05, "the hunter's max CCL deviation %.4g m is not below 0.05 m" % dev)
limit = robots["hunter"]["max_speed"]
need(limit is None or robots["hunter"]["max_commanded_speed"] <= limit * (1 + 1e-9),
     "the hunter commanded %.4g m/s above its limit" % robots["hunter"]["max_commanded_speed"])
rows = list(csv.DictReader(open(out + "/trace.csv")))
pts = [(float(r["prey.x"]), float(r["prey.y"])) for r in rows]
travel = sum(math.dist(a, b) for a, b in zip(pts, pts[1:]))
worst = max(abs(math.hypot(x - 2, y - 6) - 2) for x, y in pts)
need(worst < 0.05, "the prey left the bag's circle by %.3g m" % worst)
need(travel > 0.5, "the prey travelled only %.2f m" % travel)
print("bag_observed_run: %d rows, prey travelled %.2f m on the circle (within %.3g m), captured at t = %s s, hunter CCL deviation %.3g m"
      % (len(rows), travel, worst, robots["hunter"]["capture_time"], dev))
PY
