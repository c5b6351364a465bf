#!/usr/bin/env bash
# Runs a scenario with its processes placed on the hosts of a network-namespace test bed
# (testbed.sh): the coordinator, the recorder and each robot's agent on the host the placement
# or fleet file names, discovering each other across the hosts' switch. Root only.
# docs/TESTBED.md.
#
#   run_across.sh SCENARIO (--placement FILE | --fleet FILE [--simulate-robots]) --out DIR
#                 [options] [-- coordinator options...]
#
#   --placement FILE   which host runs what (format below)
#   --fleet FILE       a fleet file (docs/ROBOTS.md) instead: the hosts of its coordinator,
#                      recorder, discovery_server and robots (`mocam fleet hosts`; each one
#                      needed); every agent gets --fleet FILE
#   --simulate-robots  with --fleet: a stand-in `mocam robot --id X --fleet FILE` on the host
#                      of each ros2 or observed robot, started before the agents
#   --out DIR          trace.csv, summary.json, scenario.yaml and figures, as `mocam run`
#                      writes them; DIR/logs/ holds every process's output and DIR/testbed.env
#                      the figures of the run (ready time, durations, statuses)
#   --discovery M      multicast (default): profile lan, multicast on the switch
#                      peers: profile lan with MOCAM_DDS_PEERS = every host's address
#                      server: profile discovery-server, `fastdds discovery` on one host
#   --mode M           lockstep | realtime | from-scenario (default: the scenario's run.mode)
#   --hosts N          hosts of the test bed (default: the highest host the placement names)
#   --domain N         DDS domain (default: MOCAM_DOMAIN_ID, else 0; test beds are isolated)
#   --timeout S        how long the coordinator may run (default 600)
#   --tag TAG          the test bed's tag (default: a unique one)
#   --no-plot          the recorder draws no figures
#
# Placement file (a YAML subset; every robot of the scenario exactly once, hosts h1..hN):
#   coordinator: h1
#   recorder: h1
#   discovery_server: h1      # used by --discovery server only; default: the coordinator's host
#   robots:
#     prey: h2
#     hunter: h3
#
# Exit status: the coordinator's (0 converged, 1 not, 2 bad input), 1 if the recorder or an agent
# failed or a time limit expired, 2 for a bad command line or placement (nothing was started).
# Every process, namespace and link is removed at the end, also on failure or Ctrl-C.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
TESTBED=$here/testbed.sh
MOCAM=${MOCAM:-$(command -v mocam || true)}

die() { echo "run_across: $*" >&2; exit 2; }
say() { echo "[run_across] $*"; }

# --- command line ------------------------------------------------------------------------------
scenario="" placement="" fleet="" simulate_robots=0 out="" discovery=multicast mode=from-scenario hosts="" tag=""
domain=${MOCAM_DOMAIN_ID:-0} timeout=600 plot=1
coordinator_args=()
while (($#)); do
  case $1 in
    --placement) placement=${2:?--placement needs a file}; shift 2 ;;
    --fleet) fleet=${2:?--fleet needs a file}; shift 2 ;;
    --simulate-robots) simulate_robots=1; shift ;;
    --out) out=${2:?--out needs a directory}; shift 2 ;;
    --discovery) discovery=${2:?--discovery needs multicast, peers or server}; shift 2 ;;
    --mode) mode=${2:?--mode needs a value}; shift 2 ;;
    --hosts) hosts=${2:?--hosts needs a number}; shift 2 ;;
    --domain) domain=${2:?--domain needs a number}; shift 2 ;;
    --timeout) timeout=${2:?--timeout needs seconds}; shift 2 ;;
    --tag) tag=${2:?--tag needs a value}; shift 2 ;;
    --no-plot) plot=0; shift ;;
    --) shift; coordinator_args=("$@"); break ;;
    -h | --help) sed -n '2,39p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) die "unknown option '$1' (--help)" ;;
    *) [[ -z $scenario ]] || die "one scenario only ('$scenario', then '$1')"; scenario=$1; shift ;;
  esac
done
[[ -n $scenario ]] || die "no scenario file (--help)"
[[ -n $placement || -n $fleet ]] || die "no --placement or --fleet file"
[[ -z $placement || -z $fleet ]] || die "--placement or --fleet, not both"
((!simulate_robots)) || [[ -n $fleet ]] || die "--simulate-robots needs --fleet"
[[ -n $out ]] || die "no --out directory"
[[ -x $MOCAM ]] || die "no mocam binary: set MOCAM or put mocam on PATH"
case $discovery in multicast | peers | server) ;; *) die "--discovery must be multicast, peers or server, not '$discovery'" ;; esac
case $mode in lockstep | realtime | from-scenario) ;; *) die "--mode must be lockstep, realtime or from-scenario, not '$mode'" ;; esac
[[ $domain =~ ^(0|[1-9][0-9]{0,2})$ ]] && ((domain <= 232)) || die "--domain must be 0..232, not '$domain'"
[[ $timeout =~ ^[1-9][0-9]{0,4}$ ]] || die "--timeout must be whole seconds, not '$timeout'"
[[ -z $hosts || $hosts =~ ^[1-9][0-9]?$ ]] || die "--hosts must be 1..64, not '$hosts'"
[[ -z $tag || $tag =~ ^[a-z0-9]{1,16}$ ]] || die "--tag must be 1..16 characters a-z 0-9"
if [[ $discovery == server ]]; then
  command -v fastdds >/dev/null || die "--discovery server needs fastdds (Debian package fastdds-tools)"
fi

robots=$("$MOCAM" validate --robots "$scenario") || die "the scenario does not validate (above)"

# --- placement -------------------------------------------------------------------------------
declare -A PLACE=()  # coordinator, recorder, discovery_server, robot:<id> -> hK
max_host=0
parse_placement() {
  local file=$1 n=0 line in_robots=0 key value where
  [[ -f $file && -r $file ]] || die "placement file '$file' cannot be read"
  while IFS= read -r line || [[ -n $line ]]; do
    n=$((n + 1))
    where="placement $file:$n"
    line=${line%%#*}                       # comment
    line=${line%"${line##*[![:space:]]}"}  # trailing blanks
    [[ -z ${line//[[:space:]]/} ]] && continue
    [[ $line == *$'\t'* ]] && die "$where: a tab (indent with spaces)"
    if [[ $line =~ ^([a-z_]+):[[:space:]]*(.*)$ ]]; then
      key=${BASH_REMATCH[1]} value=${BASH_REMATCH[2]} in_robots=0
      case $key in
        robots)
          [[ -z $value ]] || die "$where: 'robots:' takes the robots on the lines below it"
          [[ -z ${PLACE[robots]:-} ]] || die "$where: 'robots' given twice"
          PLACE[robots]=1 in_robots=1
          continue ;;
        coordinator | recorder | discovery_server) ;;
        *) die "$where: unknown key '$key' (coordinator, recorder, discovery_server, robots; robot ids go below 'robots:', indented)" ;;
      esac
    elif ((in_robots)) && [[ $line =~ ^[[:space:]]+([A-Za-z][A-Za-z0-9_]*):[[:space:]]*(.*)$ ]]; then
      key=robot:${BASH_REMATCH[1]} value=${BASH_REMATCH[2]}
    else
      die "$where: expected 'KEY: hN' or, below 'robots:', '  ROBOT_ID: hN'; got '$line'"
    fi
    [[ $value =~ ^h([1-9][0-9]?)$ ]] || die "$where: '$value' is not a host (h1..h64)"
    ((BASH_REMATCH[1] <= 64)) || die "$where: '$value' is not a host (h1..h64)"
    [[ -z ${PLACE[$key]:-} ]] || die "$where: '${key#robot:}' placed twice"
    PLACE[$key]=$value
    ((BASH_REMATCH[1] > max_host)) && max_host=${BASH_REMATCH[1]}
  done <"$file"
  [[ -n ${PLACE[coordinator]:-} ]] || die "placement $file: no 'coordinator: hN'"
  [[ -n ${PLACE[recorder]:-} ]] || die "placement $file: no 'recorder: hN'"
  local id missing="" unknown=""
  for id in $robots; do [[ -n ${PLACE[robot:$id]:-} ]] || missing+=" $id"; done
  for key in "${!PLACE[@]}"; do
    [[ $key == robot:* ]] || continue
    grep -qx "${key#robot:}" <<<"$robots" || unknown+=" ${key#robot:}"
  done
  [[ -z $missing ]] || die "placement $file: robots of the scenario not placed:$missing"
  [[ -z $unknown ]] || die "placement $file: robots not in the scenario:$unknown"
  if [[ $discovery == server && -z ${PLACE[discovery_server]:-} ]]; then
    PLACE[discovery_server]=${PLACE[coordinator]}
  fi
}

# parse_fleet FILE: the hosts from `mocam fleet hosts` (which checks the fleet against the
# scenario and that every process has a host), into PLACE and PLANT.
declare -A PLANT=()  # robot id -> sim | ros2 | observed
parse_fleet() {
  local file=$1 lines line
  [[ -f $file && -r $file ]] || die "fleet file '$file' cannot be read"
  lines=$("$MOCAM" fleet hosts "$file" --scenario "$scenario" 2>&1) ||
    die "fleet: ${lines#mocam: error: }"
  while IFS= read -r line; do
    if [[ $line =~ ^(coordinator|recorder|discovery_server)\ h([1-9][0-9]?)$ ]]; then
      PLACE[${BASH_REMATCH[1]}]=h${BASH_REMATCH[2]}
    elif [[ $line =~ ^robot\ ([A-Za-z][A-Za-z0-9_]*)\ h([1-9][0-9]?)\ (sim|ros2|observed)$ ]]; then
      PLACE[robot:${BASH_REMATCH[1]}]=h${BASH_REMATCH[2]}
      PLANT[${BASH_REMATCH[1]}]=${BASH_REMATCH[3]}
    else
      die "fleet: unexpected line from mocam fleet hosts: '$line'"
    fi
    ((BASH_REMATCH[2] > max_host)) && max_host=${BASH_REMATCH[2]}
  done <<<"$lines"
  local id
  for id in $robots; do [[ -n ${PLACE[robot:$id]:-} ]] || die "fleet $file: robot $id has no host"; done
  if [[ $discovery == server && -z ${PLACE[discovery_server]:-} ]]; then
    PLACE[discovery_server]=${PLACE[coordinator]}
  fi
}
stand_ins=""  # the robots whose stand-in runs (--simulate-robots)
if [[ -n $fleet ]]; then
  parse_fleet "$fleet"
  fleet=$(cd "$(dirname "$fleet")" && pwd)/$(basename "$fleet")
  ros2=""
  for id in $robots; do [[ ${PLANT[$id]} == sim ]] || ros2+=" $id"; done
  if [[ -n $ros2 ]]; then
    # A ROS 2 robot moves in wall-clock time (the fleet check saw the scenario's run block).
    [[ $mode != lockstep ]] || die "--mode lockstep: ros2 or observed robots ($ros2 ) run in real time"
    for ((i = 0; i < ${#coordinator_args[@]}; i++)); do
      if [[ ${coordinator_args[i]} == --time-scale ]]; then
        [[ ${coordinator_args[i + 1]:-} =~ ^1(\.0*)?$ ]] ||
          die "--time-scale ${coordinator_args[i + 1]:-}: ros2 or observed robots ($ros2 ) run at time scale 1"
      fi
    done
    ((simulate_robots)) && stand_ins=$ros2
  fi
else
  parse_placement "$placement"
fi
if [[ -z $hosts ]]; then
  hosts=$max_host
elif ((hosts < max_host)); then
  die "--hosts $hosts, but the ${fleet:+fleet}${placement:+placement} uses h$max_host"
fi

# --- the run -----------------------------------------------------------------------------------
((EUID == 0)) || die "needs root (network namespaces)"
mkdir -p "$out/logs" || die "cannot create $out/logs"
out=$(cd "$out" && pwd)
logs=$out/logs
scenario=$(cd "$(dirname "$scenario")" && pwd)/$(basename "$scenario")

# stop_group PID SIGNAL: SIGNAL to the process group PID leads (our own children only).
stop_group() { kill "-$2" -- "-$1" 2>/dev/null || true; }

declare -A PID_OF=() AGENT_STATUS=() ENDED=()
NAMES=()
TAG=""
cleanup() {
  local status=$? name pid
  trap - EXIT INT TERM
  # Our processes, each the leader of its own process group (setsid in start), by PID: SIGTERM to
  # the group (the mocam services remove their DDS entities and shared-memory files; a
  # recorder's gnuplot goes too), SIGKILL after 5 s; then the test bed, which also ends whatever
  # is left in its namespaces.
  for name in "${NAMES[@]}"; do [[ -n ${ENDED[$name]:-} ]] || stop_group "${PID_OF[$name]}" TERM; done
  for name in "${NAMES[@]}"; do
    [[ -n ${ENDED[$name]:-} ]] && continue
    pid=${PID_OF[$name]}
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    stop_group "$pid" KILL
    wait "$pid" 2>/dev/null || true
  done
  if [[ -n $TAG ]]; then
    "$TESTBED" down "$TAG" --grace 2 || { echo "run_across: test bed $TAG not fully removed" >&2; status=1; }
  fi
  if ((status != 0)); then
    for f in "$logs"/*.log; do [[ -f $f ]] && { echo "--- $f"; tail -n 20 "$f"; }; done
  fi
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

tag_args=()
[[ -n $tag ]] && tag_args=(--tag "$tag")
TAG=$("$TESTBED" up "$hosts" "${tag_args[@]}")
say "test bed $TAG: $hosts hosts, discovery $discovery, domain $domain"

addr() { "$TESTBED" addr "$TAG" "$1"; }
peers=""
for h in $("$TESTBED" hosts "$TAG"); do peers+="${peers:+;}$(addr "$h")"; done

# The DDS environment of every process: nothing inherited, the profile of the discovery mode.
dds_env=(-u ROS_DISCOVERY_SERVER -u MOCAM_DISCOVERY_SERVER -u MOCAM_DDS_PEERS -u FASTDDS_ENVIRONMENT_FILE
         -u MOCAM_DDS_PROFILES_DIR -u ROS_DOMAIN_ID MOCAM_DOMAIN_ID="$domain" MOCAM_DDS_INTERFACE=eth1)
case $discovery in
  multicast) dds_env+=(MOCAM_DDS_PROFILE=lan) ;;
  peers) dds_env+=(MOCAM_DDS_PROFILE=lan MOCAM_DDS_PEERS="$peers") ;;
  server) dds_env+=(MOCAM_DDS_PROFILE=discovery-server
                    MOCAM_DISCOVERY_SERVER="$(addr "${PLACE[discovery_server]}"):11811") ;;
esac

# start NAME HOST CMD...: CMD on HOST in the background, output in logs/NAME.log, in a session
# and process group of its own (testbed.sh exec, nsenter, setsid and env all exec: $! is CMD's
# PID and its process group id). A Ctrl-C at the terminal therefore reaches only this script,
# which stops everything in order.
start() {
  local name=$1 host=$2
  shift 2
  "$TESTBED" exec "$TAG" "$host" setsid env "${dds_env[@]}" "$@" >"$logs/$name.log" 2>&1 &
  PID_OF[$name]=$!
  NAMES+=("$name")
  say "$name on $host ($(addr "$host")), pid $!"
}

# wait_exit NAME SECONDS: waits for NAME to exit; its status in STATUS (124: still running).
wait_exit() {
  local pid=${PID_OF[$1]} deadline=$((SECONDS + $2))
  while kill -0 "$pid" 2>/dev/null; do
    if ((SECONDS >= deadline)); then STATUS=124; return; fi
    sleep 0.2
  done
  set +e; wait "$pid"; STATUS=$?; set -e
  ENDED[$1]=1  # reaped: its PID may be reused from now on and is never signalled again
}

# write_server_profile ADDRESS: a Fast DDS profile for a discovery server (id 0) on ADDRESS only:
# UDPv4 whitelisted to ADDRESS, no shared memory, builtin transports off, the lease and
# announcement period of the mocam profiles (3 s / 1 s).
write_server_profile() {
  cat <<XML
<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by deploy/netns/run_across.sh for one run: the discovery server on $1. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>mocam.testbed.server.udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>$1</address></interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="mocam.discovery_server.testbed">
      <rtps>
        <prefix>44.53.00.5f.45.50.52.4f.53.49.4d.41</prefix>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>mocam.testbed.server.udp</transport_id></userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SERVER</discoveryProtocol>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
XML
}

# seconds NS: nanoseconds as seconds with three decimals.
seconds() { printf '%d.%03d' $(($1 / 1000000000)) $((($1 / 1000000) % 1000)); }

t0=$(date +%s%N)
if [[ $discovery == server ]]; then
  ds_host=${PLACE[discovery_server]}
  ds_addr=$(addr "$ds_host")
  # The server's UDP transport restricted to its host's address (a profile written for this
  # run): with `fastdds discovery -i 0 -l ADDRESS -p 11811` alone, it uses the builtin
  # transports (every interface, plus shared memory), and in this test bed no two clients ever
  # matched, not even two on the server's host (seen with Fast DDS 2.9.1; docs/TESTBED.md).
  write_server_profile "$ds_addr" >"$logs/discovery-server.xml"
  start discovery_server "$ds_host" fastdds discovery -i 0 -l "$ds_addr" -p 11811 \
    -x "mocam.discovery_server.testbed@$logs/discovery-server.xml"
  # Ready when its UDP port is bound in that host's namespace (/proc/net/udp is per namespace).
  port_hex=$(printf ':%04X ' 11811)
  deadline=$((SECONDS + 20))
  until "$TESTBED" exec "$TAG" "$ds_host" cat /proc/net/udp | grep -q "$port_hex"; do
    kill -0 "${PID_OF[discovery_server]}" 2>/dev/null || die "the discovery server exited (logs/discovery_server.log)"
    ((SECONDS < deadline)) || { echo "run_across: the discovery server did not bind $ds_addr:11811" >&2; exit 1; }
    sleep 0.05
  done
  say "discovery server listening on $ds_addr:11811"
fi

mode_args=()
[[ $mode != from-scenario ]] && mode_args=(--mode "$mode")
plot_args=()
((plot)) || plot_args=(--no-plot)
# The order of team_run.sh; the coordinator's ready check, not the order, decides the start.
start coordinator "${PLACE[coordinator]}" "$MOCAM" coordinator "$scenario" "${mode_args[@]}" \
  "${coordinator_args[@]}"
start recorder "${PLACE[recorder]}" "$MOCAM" recorder --out "$out" "${plot_args[@]}"
# Stand-ins before the agents: a ROS 2 robot's agent waits for its robot's first pose.
for id in $stand_ins; do
  start "robot_$id" "${PLACE[robot:$id]}" "$MOCAM" robot --id "$id" --fleet "$fleet"
done
fleet_args=()
[[ -n $fleet ]] && fleet_args=(--fleet "$fleet")
for id in $robots; do
  start "agent_$id" "${PLACE[robot:$id]}" "$MOCAM" agent --id "$id" "${fleet_args[@]}"
done

wait_exit coordinator "$timeout"
coordinator_status=$STATUS
t_coordinator=$(date +%s%N)
if ((coordinator_status == 124)); then
  say "the coordinator still runs after $timeout s; stopping everything"
  exit 1
fi
wait_exit recorder 60
recorder_status=$STATUS
failed=""
for id in $robots; do
  wait_exit "agent_$id" 30
  ((STATUS == 0)) || failed+=" $id:$STATUS"
  AGENT_STATUS[$id]=$STATUS
done
# A stand-in runs until it is stopped, as a real robot would; stopped before the /dev/shm check.
declare -A ROBOT_STATUS=()
for id in $stand_ins; do
  stop_group "${PID_OF[robot_$id]}" TERM
  wait_exit "robot_$id" 10
  ROBOT_STATUS[$id]=$STATUS
done
t_end=$(date +%s%N)

if [[ $discovery == server ]]; then
  # SIGINT: `fastdds discovery` and its fast-discovery-server shut down cleanly (SIGTERM would
  # leave the server's shared-memory files on its host).
  stop_group "${PID_OF[discovery_server]}" INT
  wait_exit discovery_server 10
  ((STATUS != 124)) || say "the discovery server did not stop on SIGINT"
fi

ready_ms=$(sed -n 's/.*ready check passed after \([0-9]*\) ms.*/\1/p' "$logs/coordinator.log" | head -n 1)
# What the hosts' /dev/shm still hold once every process is gone (a clean exit leaves nothing).
shm_left=""
for h in $("$TESTBED" hosts "$TAG"); do
  files=$("$TESTBED" shm "$TAG" "$h" | tr '\n' ' ')
  [[ -n $files ]] && shm_left+="$h: $files; "
done
{
  echo "discovery=$discovery"
  echo "hosts=$hosts"
  echo "tag=$TAG"
  echo "ready_ms=${ready_ms:-}"
  echo "coordinator_s=$(seconds $((t_coordinator - t0)))"
  echo "total_s=$(seconds $((t_end - t0)))"
  echo "coordinator_status=$coordinator_status"
  echo "recorder_status=$recorder_status"
  for id in $robots; do echo "agent_status_$id=${AGENT_STATUS[$id]}"; done
  for id in $stand_ins; do echo "robot_status_$id=${ROBOT_STATUS[$id]}"; done
  echo "shm_left='${shm_left}'"
} >"$out/testbed.env"
grep -E "ready check passed|done:" "$logs/coordinator.log" || true
say "ready after ${ready_ms:-?} ms; the coordinator ended after $(seconds $((t_coordinator - t0))) s with $coordinator_status"
[[ -z $shm_left ]] || say "left in the hosts' /dev/shm: $shm_left"

((recorder_status == 0)) || { say "the recorder exited with $recorder_status"; exit 1; }
[[ -z $failed ]] || { say "agents failed:$failed"; exit 1; }
exit "$coordinator_status"
