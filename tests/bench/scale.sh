#!/usr/bin/env bash
# Scale on one host (docs/PERFORMANCE.md "Scale on one host"): N robot
# processes of `mocam run --mode realtime` for every combination of
#
#   discovery  local (the default profile: unicast discovery on 127.0.0.1 + shared memory, in the
#              root namespace), multicast (profile lan on eth1 of a one-host network-namespace
#              test bed made by deploy/netns/testbed.sh) and server (profile discovery-server,
#              fast-discovery-server inside that test bed's host on its 127.0.0.1:11811);
#   N          robots (N/2 shadowees, each chased by one shadower);
#   rate       control rate, Hz;
#   eta        1: every robot needs every other (all-to-all subscription, docs/MATH.md C);
#              0: a shadower needs its shadowee and a shadowee its chaser (one partner);
#
# one `scale_bench run` each, and prints one table. Builds nothing: build first, e.g.
#
#   cmake -S . -B build-scale -DCMAKE_BUILD_TYPE=Release
#   cmake --build build-scale -j2 --target mocam scale_bench mocam_bag_check
#   tests/bench/scale.sh build-scale
#
# Every run is recorded as a bag too (the recorder's DIR/bag, docs/OUTPUTS.md "The bag"): the
# table gives the recorder's CPU (cores: CPU seconds per second of the run) and the states lost
# to the bag (mocam_bag_check --sequences: published, by the writers' sequence numbers, minus
# those in the bag).
#
# Environment (all optional): MOCAM_SCALE_MODES ("local multicast server"), MOCAM_SCALE_N
# ("2 8 32 64 100"), MOCAM_SCALE_RATES ("20 50"), MOCAM_SCALE_ETAS ("0 1"), MOCAM_SCALE_SECONDS
# (15: wall time of each run, at time scale 1), MOCAM_SCALE_DOMAIN (150; 150..170),
# MOCAM_SCALE_MAX_ETA1_N (100: all-to-all runs above this N are skipped), MOCAM_BENCH_OUT
# (results, default BUILD/bench-results; this script writes into its scale/ folder).
# multicast and server need root (network namespaces); without root they are skipped.
#
# Network rule: local runs stay on 127.0.0.1 and shared memory; lan and discovery-server
# participants exist only inside the test bed, whose one host has lo and eth1 on a switch that
# leads nowhere. The script prints the packets eth0 sent while it ran (must be 0).
set -euo pipefail

ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=$(cd "${1:-$ROOT/build-scale}" && pwd)
OUT=${MOCAM_BENCH_OUT:-$BUILD/bench-results}/scale
MODES=${MOCAM_SCALE_MODES:-local multicast server}
NS=${MOCAM_SCALE_N:-2 8 32 64 100}
RATES=${MOCAM_SCALE_RATES:-20 50}
ETAS=${MOCAM_SCALE_ETAS:-0 1}
SECONDS_PER_RUN=${MOCAM_SCALE_SECONDS:-15}
DOMAIN=${MOCAM_SCALE_DOMAIN:-150}
MAX_ETA1_N=${MOCAM_SCALE_MAX_ETA1_N:-100}
BENCH=$BUILD/tests/bench/scale_bench
MOCAM=$BUILD/bin/mocam
BAG_CHECK=$BUILD/tests/mocam_bag_check
TESTBED=$ROOT/deploy/netns/testbed.sh

die() { echo "scale.sh: $*" >&2; exit 2; }
for f in "$BENCH" "$MOCAM" "$BAG_CHECK"; do
  [[ -x $f ]] || die "$f is missing; build first: cmake --build $BUILD -j2 --target mocam scale_bench mocam_bag_check"
done
[[ $DOMAIN =~ ^[0-9]+$ ]] && ((DOMAIN >= 150 && DOMAIN <= 170)) || die "MOCAM_SCALE_DOMAIN must be 150..170"
for m in $MODES; do
  [[ $m == local || $m == multicast || $m == server ]] || die "unknown mode '$m' (local, multicast, server)"
done
mkdir -p "$OUT"

TAG="" SERVER_PID=""
cleanup() {
  if [[ -n $SERVER_PID ]]; then kill -INT "$SERVER_PID" 2>/dev/null || true; wait "$SERVER_PID" 2>/dev/null || true; fi
  if [[ -n $TAG ]]; then "$TESTBED" down "$TAG" >/dev/null 2>&1 || true; fi
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

ETH0_BEFORE=$(cat /sys/class/net/eth0/statistics/tx_packets 2>/dev/null || echo 0)
echo "scale.sh: $(date -Is), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg); modes '$MODES'," \
  "N '$NS', rates '$RATES', eta '$ETAS', $SECONDS_PER_RUN s per run; results in $OUT" | tee "$OUT/machine.txt"

# server_up: fast-discovery-server on the test bed's host, on its 127.0.0.1:11811 (profile
# mocam.discovery_server.host: UDP on 127.0.0.1 only), ready once the port is bound there.
server_up() {
  "$TESTBED" exec "$TAG" h1 fast-discovery-server \
    -x "mocam.discovery_server.host@$ROOT/deploy/profiles/discovery-server.xml" \
    >"$OUT/discovery-server.log" 2>&1 &
  SERVER_PID=$!  # testbed.sh exec ends in exec nsenter, which execs the server: its PID
  local deadline=$((SECONDS + 20))
  until "$TESTBED" exec "$TAG" h1 ss -Huln 'sport = :11811' | grep -q 11811; do
    ((SECONDS < deadline)) || die "the discovery server did not bind 127.0.0.1:11811 (see $OUT/discovery-server.log)"
    kill -0 "$SERVER_PID" 2>/dev/null || die "the discovery server exited (see $OUT/discovery-server.log)"
    sleep 0.2
  done
}

# server_down: SIGINT, which shuts it down cleanly.
server_down() {
  [[ -n $SERVER_PID ]] || return 0
  kill -INT "$SERVER_PID" 2>/dev/null || true
  wait "$SERVER_PID" 2>/dev/null || true
  SERVER_PID=""
}

for mode in $MODES; do
  wrap=() profile=local
  if [[ $mode != local ]]; then
    if ((EUID != 0)); then echo "scale.sh: $mode needs root (network namespaces): skipped" >&2; continue; fi
    TAG=$("$TESTBED" up 1)
    wrap=(--wrap "$TESTBED exec $TAG h1")
    if [[ $mode == multicast ]]; then profile=lan; else profile=discovery-server; fi
  fi
  for n in $NS; do
    for rate in $RATES; do
      for eta in $ETAS; do
        if [[ $eta != 0 ]] && ((n > MAX_ETA1_N)); then continue; fi
        name=$mode-N$n-r$rate-eta$eta
        rm -rf "${OUT:?}/$name"
        [[ $mode == server ]] && server_up
        set +e
        # Only the DDS environment of the mode reaches the processes.
        envs=()
        [[ $mode == multicast ]] && envs=(MOCAM_DDS_INTERFACE=eth1)
        [[ $mode == server ]] && envs=(MOCAM_DISCOVERY_SERVER=127.0.0.1:11811)
        env -u MOCAM_DDS_PROFILE -u MOCAM_DDS_PEERS -u ROS_DISCOVERY_SERVER -u FASTDDS_ENVIRONMENT_FILE \
          -u MOCAM_DDS_INTERFACE -u MOCAM_DISCOVERY_SERVER -u MOCAM_DOMAIN_ID "${envs[@]}" \
          "$BENCH" run --mocam "$MOCAM" --robots "$n" --rate "$rate" --eta "$eta" \
          --seconds "$SECONDS_PER_RUN" --profile "$profile" --domain "$DOMAIN" "${wrap[@]}" \
          --label "$mode" --out "$OUT/$name" --json "$OUT/$name.json" | tee -a "$OUT/summary.txt"
        set -e
        [[ $mode == server ]] && server_down
        # States published and in the run's bag, into the run's JSON.
        "$BAG_CHECK" "$OUT/$name/bag" --sequences >"$OUT/$name.bag.txt" 2>&1 || true
        python3 - "$OUT/$name.json" "$OUT/$name.bag.txt" <<'EOF' || true
import json, re, sys
r = json.load(open(sys.argv[1]))
m = re.search(r"states: (\d+) robots, published (\d+), in the bag (\d+), lost (\d+)",
              open(sys.argv[2]).read())
r["bag"] = ({"robots": int(m[1]), "published": int(m[2]), "in_bag": int(m[3]), "lost": int(m[4])}
            if m else None)
json.dump(r, open(sys.argv[1], "w"), indent=2)
EOF
        grep -h "^states: " "$OUT/$name.bag.txt" | tee -a "$OUT/summary.txt" || true
        # The run's output directory is not needed (trace and figures of a benchmark team).
        rm -rf "${OUT:?}/$name"
      done
    done
  done
  if [[ -n $TAG ]]; then "$TESTBED" down "$TAG"; TAG=""; fi
done
ETH0_AFTER=$(cat /sys/class/net/eth0/statistics/tx_packets 2>/dev/null || echo 0)
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg); eth0 tx packets while running: $((ETH0_AFTER - ETH0_BEFORE))" |
  tee -a "$OUT/machine.txt"

python3 - "$OUT" <<'EOF'
import glob, json, os, sys
out = sys.argv[1]
rows = []
for p in sorted(glob.glob(os.path.join(out, "*.json"))):
    r = json.load(open(p))
    rows.append(r)
order = {"local": 0, "multicast": 1, "server": 2}
rows.sort(key=lambda r: (order.get(r["label"], 9), r["eta"], r["rate_hz"], r["robots"]))
hdr = ("discovery", "eta", "Hz", "N", "ready s", "missed %", "worst %", "agent CPU mean/max",
       "agent RSS peak mean/max MB", "coord/rec peak MB", "rec CPU", "bag lost/published",
       "run cores", "other cores", "load 1m before/after")
def f(v, d=2):
    return "-" if v is None or v < 0 else ("%.*f" % (d, v))
table = []
for r in rows:
    a = r["cpu_cores"]["agent"]; h = r["peak_rss_mb"]["agent"]
    table.append((r["label"], "%g" % r["eta"], "%g" % r["rate_hz"], str(r["robots"]),
                  f(r["ready_s"]) if r["ready"] else "NOT READY",
                  f(100 * r["missed_share"], 3) if r["missed_share"] >= 0 else "-",
                  f(100 * r["worst_agent_missed_share"]),
                  "%.3f / %.3f" % (a["mean"], a["max"]),
                  "%.1f / %.1f" % (h["mean"], h["max"]),
                  "%.1f / %.1f" % (r["peak_rss_mb"]["coordinator"]["max"], r["peak_rss_mb"]["recorder"]["max"]),
                  "%.3f" % r["cpu_cores"]["recorder"]["max"],
                  "%d / %d" % (r["bag"]["lost"], r["bag"]["published"]) if r.get("bag") else "no bag",
                  f(r["run_cores"]), f(r["other_cores"]),
                  "%s / %s" % (r["load_before"].split()[0], r["load_after"].split()[0])))
w = [max(len(x[i]) for x in table + [hdr]) for i in range(len(hdr))]
print()
print("  ".join(hdr[i].ljust(w[i]) for i in range(len(hdr))))
print("  ".join("-" * w[i] for i in range(len(hdr))))
for t in table:
    print("  ".join(t[i].ljust(w[i]) for i in range(len(hdr))))
t100 = [r for r in rows if r["robots"] == 100 and r["rate_hz"] == 20]
for r in t100:
    ok = r["ready"] and 0 <= r["missed_share"] < 0.01
    print("target 100 robots at 20 Hz, < 1 %% missed (%s, eta %g): %s" % (r["label"], r["eta"], "met" if ok else "NOT met"))
    b = r.get("bag")
    print("target 100 robots at 20 Hz recorded, 0 states lost (%s, eta %g): %s" % (
        r["label"], r["eta"], ("met (%d of %d in the bag; recorder %.3f cores, peak %.1f MB)" % (
            b["in_bag"], b["published"], r["cpu_cores"]["recorder"]["max"],
            r["peak_rss_mb"]["recorder"]["max"]) if b and b["lost"] == 0 and b["published"] > 0
         else "NOT met (%s)" % (b if b else "no bag"))))
mem = [r["peak_rss_mb"]["agent"]["max"] for r in rows if r["ready"]]
if mem:
    print("target <= 40 MB resident per robot process: largest agent peak %.1f MB -> %s" % (max(mem), "met" if max(mem) <= 40 else "NOT met"))
EOF
