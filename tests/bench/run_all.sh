#!/usr/bin/env bash
# Runs every benchmark of tests/bench against an existing build and prints one table
# (docs/PERFORMANCE.md). Builds nothing: build first, e.g.
#
#   cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release && cmake --build build-bench -j2
#   tests/bench/run_all.sh build-bench
#
# What it runs, in this order (about 15 minutes on the 2-core project machine):
#   1. core_bench: the pure core (5 repetitions, medians);
#   2. dds_bench cpu: mocam's own code per received sample, without DDS;
#   3. dds_bench latency: mocam's DDS path against bare Fast DDS, interleaved rounds,
#      shared memory and UDP on loopback, lock-step and real-time state QoS;
#   4. dds_bench throughput: `mocam run --mode lockstep` of paper scenario 1 (whole run) and of
#      eight-robots-obstacles (t_max cut to MOCAM_BENCH_E8_TMAX scenario seconds), each between
#      two bare round-trip measurements and followed by the bare lock-step exchange of its robots;
#   4b. dds_bench delivery: CPU per delivered sample of bare Fast DDS, one writer to three reader
#      processes, the shared-memory transport against data-sharing, alternating (about 2 minutes);
#   5. scale: tests/bench/scale.sh, N robot processes in real time (scale_bench). By default the
#      one row of the 100-robot target: discovery server (root; without root the local profile),
#      N = 100, 20 Hz, η = 0, about 2 minutes, recorded as a bag (states published and in it). MOCAM_BENCH_SCALE=grid runs scale.sh's whole
#      default grid instead (about 30 minutes); MOCAM_SCALE_* variables set in the environment
#      are passed on and override either (docs/PERFORMANCE.md "Scale on one host").
#
# Every DDS participant is confined to this host (local profile: 127.0.0.1 + shared memory);
# the script prints the packets eth0 sent while it ran, which must be 0 (other programs on the
# machine could add to that counter; nothing of ours does).
#
# Environment: MOCAM_BENCH_OUT (results, default BUILD/bench-results), MOCAM_BENCH_DOMAIN
# (first of three DDS domains, default 211), MOCAM_BENCH_SAMPLES (latency samples per
# configuration and path, default 20000), MOCAM_BENCH_ROUNDS (default 20),
# MOCAM_BENCH_E8_TMAX (default 20), MOCAM_BENCH_SCALE (row | grid, default row),
# MOCAM_BENCH_SKIP (comma list of core,cpu,latency,throughput,delivery,scale).
#
# Last it prints the targets as markdown table rows, from which docs/PERFORMANCE.md's targets
# table is regenerated (the load average of the run is in machine.txt and in the rows' notes).
set -euo pipefail

ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=$(cd "${1:-$ROOT/build-bench}" && pwd)
OUT=${MOCAM_BENCH_OUT:-$BUILD/bench-results}
DOMAIN=${MOCAM_BENCH_DOMAIN:-211}
SAMPLES=${MOCAM_BENCH_SAMPLES:-20000}
ROUNDS=${MOCAM_BENCH_ROUNDS:-20}
E8_TMAX=${MOCAM_BENCH_E8_TMAX:-20}
SKIP=${MOCAM_BENCH_SKIP:-}
SCALE_GRID=${MOCAM_BENCH_SCALE:-row}
[[ $SCALE_GRID == row || $SCALE_GRID == grid ]] || { echo "run_all.sh: MOCAM_BENCH_SCALE must be row or grid, not '$SCALE_GRID'" >&2; exit 2; }

CORE=$BUILD/tests/bench/core_bench
DDS=$BUILD/tests/bench/dds_bench
SCALE=$BUILD/tests/bench/scale_bench
MOCAM=$BUILD/bin/mocam
skip() { [[ ",$SKIP," == *",$1,"* ]]; }
needed=("$CORE" "$DDS" "$MOCAM")
skip scale || needed+=("$SCALE" "$BUILD/tests/mocam_bag_check")
for f in "${needed[@]}"; do
  if [[ ! -x $f ]]; then
    echo "run_all.sh: $f is missing; build first: cmake --build $BUILD -j2" >&2
    exit 2
  fi
done

mkdir -p "$OUT"
ETH0_BEFORE=$(cat /sys/class/net/eth0/statistics/tx_packets 2>/dev/null || echo 0)
{
  echo "date: $(date -Is)"
  echo "host: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
  echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "git: $(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo '?')" \
       "$(git -C "$ROOT" status --porcelain 2>/dev/null | wc -l) changed files in the working tree"
} > "$OUT/machine.txt"
cat "$OUT/machine.txt"

if ! skip core; then
  echo "== core_bench" >&2
  "$CORE" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    --benchmark_out="$OUT/core.json" --benchmark_out_format=json > "$OUT/core.txt"
fi
if ! skip cpu; then
  echo "== dds_bench cpu" >&2
  "$DDS" cpu > "$OUT/cpu.txt"
fi
if ! skip latency; then
  echo "== dds_bench latency ($SAMPLES samples x 5 paths x 4 configurations, $ROUNDS rounds)" >&2
  "$DDS" latency --samples "$SAMPLES" --rounds "$ROUNDS" --domain "$DOMAIN" \
    --json "$OUT/latency.json" > "$OUT/latency.txt"
fi
if ! skip delivery; then
  echo "== dds_bench delivery (shared-memory transport vs data-sharing, 3 rounds)" >&2
  "$DDS" delivery --samples 3000 --rate 1000 --readers 3 --rounds 3 --domain "$DOMAIN" \
    --json "$OUT/delivery.json" > "$OUT/delivery.txt" || true
fi
if ! skip throughput; then
  echo "== dds_bench throughput: paper-scenario-1" >&2
  "$DDS" throughput --mocam "$MOCAM" --scenario "$ROOT/deploy/scenarios/paper-scenario-1.yaml" \
    --out "$OUT/run-paper-scenario-1" --domain $((DOMAIN + 1)) --ping-domain $((DOMAIN + 2)) \
    --json "$OUT/throughput-paper-scenario-1.json" > "$OUT/throughput-paper-scenario-1.txt" || true
  echo "== dds_bench throughput: eight-robots-obstacles (t_max $E8_TMAX s)" >&2
  "$DDS" throughput --mocam "$MOCAM" --scenario "$ROOT/deploy/scenarios/eight-robots-obstacles.yaml" \
    --out "$OUT/run-eight-robots-obstacles" --domain $((DOMAIN + 1)) --ping-domain $((DOMAIN + 2)) \
    --t-max "$E8_TMAX" --json "$OUT/throughput-eight-robots-obstacles.json" \
    > "$OUT/throughput-eight-robots-obstacles.txt" || true
fi
if ! skip scale; then
  scale_env=()
  if [[ $SCALE_GRID == row ]]; then
    # The 100-robot target's row; the discovery server needs root (a network-namespace test bed).
    if ((EUID == 0)); then row_mode=server; else row_mode=local; fi
    scale_env=(MOCAM_SCALE_MODES="${MOCAM_SCALE_MODES:-$row_mode}" MOCAM_SCALE_N="${MOCAM_SCALE_N:-100}"
               MOCAM_SCALE_RATES="${MOCAM_SCALE_RATES:-20}" MOCAM_SCALE_ETAS="${MOCAM_SCALE_ETAS:-0}")
  fi
  echo "== scale: tests/bench/scale.sh (N robot processes in real time; ${scale_env[*]:-whole grid})" >&2
  rm -f "$OUT"/scale/*.json
  env "${scale_env[@]}" MOCAM_BENCH_OUT="$OUT" "$ROOT/tests/bench/scale.sh" "$BUILD" > "$OUT/scale.txt" 2>&1 || true
fi
ETH0_AFTER=$(cat /sys/class/net/eth0/statistics/tx_packets 2>/dev/null || echo 0)
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$OUT/machine.txt"
# Port files of our domains left behind (segments have random names: other programs' runs on
# this host create and leave them too, so only the ports can be attributed).
NEW_SHM=0
for d in "$DOMAIN" $((DOMAIN + 1)) $((DOMAIN + 2)); do
  lo=$((7400 + 250 * d)); hi=$((lo + 249))
  for f in /dev/shm/fastrtps_port* /dev/shm/sem.fastrtps_port*; do
    [[ -e $f ]] || continue
    p=$(basename "$f" | sed -E 's/^(sem\.)?fastrtps_port([0-9]+).*/\2/')
    if (( p >= lo && p <= hi )); then NEW_SHM=$((NEW_SHM + 1)); fi
  done
done

python3 - "$OUT" "$((ETH0_AFTER - ETH0_BEFORE))" "$NEW_SHM" <<'EOF'
import json, os, sys
out, eth0, new_shm = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
def load(name):
    p = os.path.join(out, name)
    return json.load(open(p)) if os.path.exists(p) else None
rows = []
def row(section, what, value, baseline="", ratio="", target=""):
    rows.append((section, what, value, baseline, ratio, target))

core = load("core.json")
if core:
    med = {b["run_name"]: b for b in core["benchmarks"] if b.get("aggregate_name") == "median"}
    def t(name):
        b = med.get(name)
        return None if b is None else (b["cpu_time"], b["time_unit"])
    for name, label in [("BM_PaperShareInput/scenario:1/robot:0", "ShareInput, paper 1, shadowee"),
                        ("BM_PaperShareInput/scenario:1/robot:1", "ShareInput, paper 1, shadower"),
                        ("BM_PaperShareInput/scenario:2/robot:0", "ShareInput, paper 2, shadowee"),
                        ("BM_PaperShareInput/scenario:2/robot:1", "ShareInput, paper 2, shadower"),
                        ("BM_ShareInput/robots:128/obstacles:16/shadower:0", "ShareInput, 128 robots, 16 obstacles"),
                        ("BM_AllInputs/robots:128/obstacles:0", "AllInputs, 128 robots"),
                        ("BM_SimulatePaperScenario1/record:0", "simulate paper 1, 200k RK4 steps"),
                        ("BM_SimulatePaperScenario1/record:1", "  same, recording every 0.1 s")]:
        v = t(name)
        if v:
            target = ""
            if name.startswith("BM_PaperShareInput"):
                target = "< 1 us: " + ("met" if v[0] < 1000 else "NOT met")
            if name.endswith("record:0"):
                target = "< 0.2 s: " + ("met" if v[0] < 200 else "NOT met")
            row("core (median CPU)", label, "%.0f %s" % v, "", "", target)

lat = load("latency.json")
if lat:
    for r in lat["rows"]:
        what = "%s %s %s" % (r["transport"], r["qos"], r["metric"])
        if r.get("baseline") == "alternate-bare":
            # bare and mocam in the same processes, taking turns sample by sample
            ab, am = r["alternate-bare"], r["alternate-mocam"]
            for q, key, limit in (("p50", "p50_us", 1.10), ("p99", "p99_us", 1.5)):
                ratio = am[key] / ab[key] if ab[key] else 0
                target = ""
                if r["metric"] == "one-way":
                    target = "<= %.2fx: %s" % (limit, "met" if ratio <= limit else "NOT met")
                row("latency (us)", "%s %s, alternate" % (what, q), "%.1f" % am[key],
                    "%.1f" % ab[key], "%.2fx" % ratio, target)
            continue
        b, m, h, i = r["bare"], r["mocam"], r["handoff"], r["inbox"]
        for q, key, limit in (("p50", "p50_us", 1.10), ("p99", "p99_us", 1.5), ("p99.9", "p999_us", None)):
            ratio = m[key] / b[key] if b[key] else 0
            target = ""
            if r["metric"] == "one-way" and limit:
                target = "<= %.2fx: %s" % (limit, "met" if ratio <= limit else "NOT met")
            row("latency (us)", "%s %s" % (what, q), "%.1f" % m[key], "%.1f" % b[key],
                "%.2fx (hand-off %.2fx, inbox %.2fx)" % (ratio, h[key] / b[key] if b[key] else 0,
                                                          i[key] / b[key] if b[key] else 0), target)
    for pr in lat.get("paired", []):
        if pr["path"] == "inbox":
            continue
        row("latency (us)", "%s %s one-way p50, %s / %s by round" % (pr["transport"], pr["qos"],
            pr["path"], pr["baseline"]), "", "", "median %.2fx (%.2f .. %.2f, %d rounds)" % (
            pr["median"], min(pr["ratios"]), max(pr["ratios"]), len(pr["ratios"])), "")
    row("latency (us)", "samples per path and configuration", str(lat["rows"][0]["mocam"]["samples"]))
for name in ("paper-scenario-1", "eight-robots-obstacles"):
    th = load("throughput-%s.json" % name)
    if not th:
        continue
    row("lock-step (steps/s)", "%s (%d robots) vs 1/(4 bare rtt p50)" % (name, th["robots"]),
        "%.0f" % th["steps_per_s"], "%.0f" % th["latency_bound_steps_per_s"],
        "%.1f%%" % (100 * th["share_of_latency_bound"]),
        ">= 70%%: %s" % ("met" if th["share_of_latency_bound"] >= 0.7 else "NOT met"))
    if "one_way_bound_steps_per_s" in th:
        row("lock-step (steps/s)", "  same vs 1/(4 bare one-way p50)", "%.0f" % th["steps_per_s"],
            "%.0f" % th["one_way_bound_steps_per_s"],
            "%.1f%%" % (100 * th["steps_per_s"] / th["one_way_bound_steps_per_s"]
                        if th["one_way_bound_steps_per_s"] else 0), "")
    row("lock-step (steps/s)", "  same vs min(that, CPU bound)", "%.0f" % th["steps_per_s"],
        "%.0f" % th["bound_steps_per_s"], "%.1f%%" % (100 * th["share_of_bound"]),
        ">= 70%%: %s" % ("met" if th["share_of_bound"] >= 0.7 else "NOT met"))
    x = th.get("bare_exchange")
    if x:
        row("lock-step (steps/s)", "  same vs bare exchange (same robots, peers, watchers, QoS)",
            "%.0f" % th["steps_per_s"], "%.0f" % x["steps_per_s"], "%.1f%%" % (100 * x["share"]),
            "")
dl = load("delivery.json")
if dl:
    for r in dl["summary"]:
        rs = r["ratios_by_round"]
        row("delivery (us CPU)", "%s: data-sharing vs SHM transport, 1 writer -> 3 readers" % r["qos"],
            "%.1f" % r["datasharing_us_per_delivery"], "%.1f" % r["shm_us_per_delivery"],
            ("by round %s" % " ".join("%.2f" % x for x in rs)) if rs else "",
            "<= 0.5: %s" % ("met" if rs and max(rs) <= 0.5 else "NOT met"))
import glob
scale = [json.load(open(p)) for p in sorted(glob.glob(os.path.join(out, "scale", "*.json")))]
for r in scale:
    if r["robots"] != 100 or r["rate_hz"] != 20:
        continue
    ok = r["ready"] and 0 <= r["missed_share"] < 0.01
    row("scale (100 robots, 20 Hz)", "%s, eta %g: missed periods (agent CPU mean %.3f cores, load %s)" % (
        r["label"], r["eta"], r["cpu_cores"]["agent"]["mean"], r.get("load_before", "?")),
        ("%.2f%%" % (100 * r["missed_share"])) if r["ready"] else "not ready",
        "", "", "< 1%%: %s" % ("met" if ok else "NOT met"))
    b = r.get("bag")
    row("scale (100 robots, 20 Hz)", "%s, eta %g: states lost to the bag, of %s published (recorder %.3f cores, peak %.1f MB)" % (
        r["label"], r["eta"], b["published"] if b else "?", r["cpu_cores"]["recorder"]["max"],
        r["peak_rss_mb"]["recorder"]["max"]),
        str(b["lost"]) if b else "no bag", "", "",
        "0: %s" % ("met" if b and b["lost"] == 0 and b["published"] > 0 else "NOT met"))
if scale:
    peak = max((r["peak_rss_mb"]["agent"]["max"] for r in scale if r["ready"]), default=0.0)
    row("scale", "largest agent peak RSS (MB), over %d runs" % len(scale), "%.1f" % peak, "", "",
        "<= 40 MB: %s" % ("met" if 0 < peak <= 40 else "NOT met"))
row("network rule", "eth0 tx packets while benchmarking", str(eth0), "", "", "0: " + ("met" if eth0 == 0 else "CHECK"))
row("network rule", "port files of our domains left in /dev/shm", str(new_shm), "", "", "0: " + ("met" if new_shm == 0 else "CHECK"))

w = [max(len(str(r[i])) for r in rows + [("section", "what", "mocam / value", "baseline", "ratio", "target")]) for i in range(6)]
hdr = ("section", "what", "mocam / value", "baseline", "ratio", "target")
print()
print("  ".join(str(hdr[i]).ljust(w[i]) for i in range(6)))
print("  ".join("-" * w[i] for i in range(6)))
for r in rows:
    print("  ".join(str(r[i]).ljust(w[i]) for i in range(6)))

# The targets, as rows of docs/PERFORMANCE.md's targets table (every row that has a target).
machine = open(os.path.join(out, "machine.txt")).read().split("\n")
git = next((l[5:] for l in machine if l.startswith("git: ")), "?")
load = " / ".join(l.split(": ", 1)[1] for l in machine if l.startswith("load "))
print()
print("targets (markdown; git %s, load average before / after %s):" % (git, load))
print()
print("| section | what | figure | baseline | ratio | target |")
print("| --- | --- | --- | --- | --- | --- |")
for r in rows:
    if r[5]:
        print("| " + " | ".join(str(c).replace("|", "/") for c in r) + " |")
EOF
echo
echo "details: $OUT/*.txt, *.json; machine and load: $OUT/machine.txt"
