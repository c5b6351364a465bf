#!/usr/bin/env python3
"""limits_check.py RUN_DIR: every commanded motion of a run within its robot's limits.

Reads RUN_DIR/summary.json (each robot's kinematics, max_speed, max_turn_rate and the largest
commanded speed and turn rate the producer saw) and RUN_DIR/trace.csv (per row the velocity of
a holonomic robot, <id>.vx/.vy, tangential part included for a shadower; a unicycle's forward
speed <id>.v and turn rate <id>.omega), docs/MATH.md E, F. Exit 0 if every one is within its
limit up to rounding (relative 1e-9), 1 if not, 2 on bad input. With --expect-binding, also
fails unless some robot's peak reaches its limit (so that the run tested the limits at all).
"""
import csv
import json
import math
import sys

ROUNDING = 1e-9


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    if len(args) != 1:
        print("usage: limits_check.py RUN_DIR [--expect-binding]", file=sys.stderr)
        return 2
    expect_binding = "--expect-binding" in argv
    run = args[0]
    try:
        with open(f"{run}/summary.json", encoding="utf-8") as f:
            summary = json.load(f)
        with open(f"{run}/trace.csv", encoding="utf-8", newline="") as f:
            rows = list(csv.DictReader(f))
    except (OSError, ValueError) as e:
        print(f"limits_check: {e}", file=sys.stderr)
        return 2
    if not rows:
        print("limits_check: the trace has no rows", file=sys.stderr)
        return 2

    def peak(columns):
        """The largest |value| (or norm of the columns) over the rows with every cell filled."""
        best = 0.0
        for row in rows:
            cells = [row[c] for c in columns]
            if any(c in ("", "nan") for c in cells):
                continue
            best = max(best, math.hypot(*(float(c) for c in cells)))
        return best

    over = []
    binding = []
    for robot in summary["robots"]:
        rid = robot["id"]
        unicycle = robot.get("kinematics") == "unicycle"
        checks = []
        if robot.get("max_speed") is not None:
            cols = [f"{rid}.v"] if unicycle else [f"{rid}.vx", f"{rid}.vy"]
            checks.append(("speed", robot["max_speed"], peak(cols), robot["max_commanded_speed"]))
        if unicycle and robot.get("max_turn_rate") is not None:
            checks.append(("turn rate", robot["max_turn_rate"], peak([f"{rid}.omega"]),
                           robot["max_commanded_turn_rate"]))
        for what, limit, in_trace, in_summary in checks:
            print(f"{rid} {what}: limit {limit:.17g}, trace peak {in_trace:.17g}, "
                  f"summary peak {in_summary}")
            if in_summary is None:
                over.append(f"{rid} {what}: summary.json has no commanded peak")
                continue
            for where, value in (("trace.csv", in_trace), ("summary.json", in_summary)):
                if value > limit * (1 + ROUNDING):
                    over.append(f"{rid} {what} {value:.17g} > {limit:.17g} in {where}")
            if in_summary >= limit * (1 - ROUNDING):
                binding.append(f"{rid} {what}")
    for line in over:
        print(f"OVER THE LIMIT: {line}")
    if expect_binding and not binding:
        print("no robot reached a limit: the run did not test them")
        return 1
    print(f"limits reached by: {', '.join(binding) or 'none'}")
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
