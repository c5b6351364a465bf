#!/usr/bin/env bash
# mocam network-namespace test bed: N "hosts" on this machine, joined by one switch, with no way
# off the machine. Root only. docs/TESTBED.md describes it.
#
#   testbed.sh up N [--tag TAG] [--subnet A.B.C]   make hosts h1..hN; prints the tag
#   testbed.sh exec TAG HOST CMD [ARG...]           run CMD on HOST (h1..hN) in the current
#                                                   directory, with the current environment
#   testbed.sh addr TAG HOST                        HOST's IPv4 address
#   testbed.sh hosts TAG                            h1..hN, one per line
#   testbed.sh pids TAG [HOST]                      PIDs of the processes running on the host(s)
#   testbed.sh shm TAG HOST                         files in HOST's own /dev/shm
#   testbed.sh link TAG HOST up|down                restore / cut HOST's link to the switch
#   testbed.sh check TAG                            verify the isolation (done by `up` as well)
#   testbed.sh down TAG [--grace S]                 stop every process on the hosts (SIGTERM,
#                                                   SIGKILL after S s, default 5), remove all
#   testbed.sh list                                 the tags of the test beds that exist
#
# What `up` makes, all of it inside namespaces it creates (nothing in the root namespace):
#   mocam-TAG-sw   the switch: bridge br0 with one port hK per host, no address, no uplink
#   mocam-TAG-hK   host K: lo up, eth1 (the other end of port hK) with A.B.C.K/24, a route for
#                  multicast (224.0.0.0/4) on eth1 and no other route: no default route, so
#                  nothing can be sent to any address outside A.B.C.0/24
#   each host also gets a private mount namespace with its own tmpfs on /dev/shm, held by one
#   `sleep` process: processes on different hosts never share memory (as separate machines),
#   and Fast DDS's shared-memory files never reach the machine's /dev/shm; they vanish with
#   the host.
# Subnets must be private (10/8, 172.16/12, 192.168/16). Test beds never see each other, so
# parallel test beds may use the same subnet; the default is 10.231.0.
# State: /run/mocam-testbed/TAG/. `down` finds the namespaces by name even if the state is lost.
set -euo pipefail

readonly STATE_ROOT=/run/mocam-testbed
readonly PREFIX=mocam-
readonly MAX_HOSTS=64
readonly IFACE=eth1

die() { echo "testbed: $*" >&2; exit 2; }

# --- validation --------------------------------------------------------------------------------
valid_tag() { [[ $1 =~ ^[a-z0-9]{1,16}$ ]]; }
check_tag() { valid_tag "$1" || die "bad tag '$1': 1..16 characters a-z 0-9"; }

# check_subnet A.B.C: three decimal octets of a private /24.
check_subnet() {
  local s=$1 a b c
  [[ $s =~ ^(0|[1-9][0-9]{0,2})\.(0|[1-9][0-9]{0,2})\.(0|[1-9][0-9]{0,2})$ ]] ||
    die "bad subnet '$s': expected A.B.C (the first three octets of a /24)"
  a=${BASH_REMATCH[1]} b=${BASH_REMATCH[2]} c=${BASH_REMATCH[3]}
  ((a <= 255 && b <= 255 && c <= 255)) || die "bad subnet '$s': octets are 0..255"
  if ! ((a == 10 || (a == 172 && b >= 16 && b <= 31) || (a == 192 && b == 168))); then
    die "subnet '$s' is not private (10.0.0.0/8, 172.16.0.0/12, 192.168.0.0/16)"
  fi
}

ns_switch() { echo "${PREFIX}$1-sw"; }
ns_host() { echo "${PREFIX}$1-$2"; }
state_dir() { echo "$STATE_ROOT/$1"; }

# check_bed TAG: the test bed exists.
check_bed() {
  check_tag "$1"
  [[ -f $(state_dir "$1")/hosts ]] || die "no test bed '$1' (testbed.sh list)"
}

# check_host TAG HOST: HOST is hK of the test bed.
check_host() {
  local n; n=$(<"$(state_dir "$1")/hosts")
  [[ $2 =~ ^h([1-9][0-9]*)$ ]] && ((BASH_REMATCH[1] <= n)) ||
    die "bad host '$2' for test bed '$1': expected h1..h$n"
}

require_root() {
  ((EUID == 0)) || die "needs root (ip netns, mounts)"
  command -v ip >/dev/null && command -v nsenter >/dev/null && command -v unshare >/dev/null ||
    die "needs ip (iproute2), nsenter and unshare (util-linux)"
}

# --- namespaces and processes ------------------------------------------------------------------
# ns_inode NAME: the inode of network namespace NAME (empty if it does not exist).
ns_inode() { stat -L -c %i "/run/netns/$1" 2>/dev/null || true; }

# holder_pid TAG HOST: the PID of HOST's holder, checked to still be in HOST's namespace (a
# recorded PID could have been reused).
holder_pid() {
  local file pid want
  file=$(state_dir "$1")/$2.holder
  [[ -f $file ]] || die "host $2 of test bed '$1' has no holder process"
  pid=$(<"$file")
  want=$(ns_inode "$(ns_host "$1" "$2")")
  [[ -n $want && $(stat -L -c %i "/proc/$pid/ns/net" 2>/dev/null) == "$want" ]] ||
    die "the holder of host $2 of test bed '$1' is gone; run testbed.sh down $1"
  echo "$pid"
}

# stop_namespace NAME GRACE: SIGTERM to every process in network namespace NAME, SIGKILL to
# those left after GRACE seconds, until none is left. Only processes of namespaces this tool
# made are ever signalled, by PID.
stop_namespace() {
  local ns=$1 grace=$2 pids deadline
  pids=$(ip netns pids "$ns" 2>/dev/null || true)
  [[ -z $pids ]] && return 0
  kill -TERM $pids 2>/dev/null || true
  deadline=$((SECONDS + grace))
  while [[ -n $(ip netns pids "$ns" 2>/dev/null || true) ]]; do
    if ((SECONDS >= deadline)); then
      pids=$(ip netns pids "$ns" 2>/dev/null || true)
      [[ -n $pids ]] && kill -KILL $pids 2>/dev/null || true
    fi
    sleep 0.1
    ((SECONDS < deadline + 10)) || { echo "testbed: processes of $ns do not die: $pids" >&2; return 1; }
  done
}

# --- commands ----------------------------------------------------------------------------------
cmd_down() {
  local tag=$1 grace=5 ns status=0
  shift
  while (($#)); do
    case $1 in
      --grace) [[ ${2:-} =~ ^[0-9]{1,3}$ ]] || die "--grace needs whole seconds"; grace=$2; shift 2 ;;
      *) die "down: unknown argument '$1'" ;;
    esac
  done
  check_tag "$tag"
  # Hosts first (their processes), the switch last; found by name, so a half-made or half-removed
  # test bed is removed as well.
  local all=()
  while read -r ns _; do
    [[ $ns == "${PREFIX}${tag}-"* ]] && all+=("$ns")
  done < <(ip netns list 2>/dev/null)
  for ns in "${all[@]}"; do
    [[ $ns == *-sw ]] && continue
    stop_namespace "$ns" "$grace" || status=1
    ip netns del "$ns" 2>/dev/null || { echo "testbed: could not delete $ns" >&2; status=1; }
  done
  for ns in "${all[@]}"; do
    [[ $ns == *-sw ]] || continue
    stop_namespace "$ns" "$grace" || status=1
    ip netns del "$ns" 2>/dev/null || { echo "testbed: could not delete $ns" >&2; status=1; }
  done
  rm -rf "$(state_dir "$tag")"
  return $status
}

cmd_up() {
  local n=${1:-} tag="" subnet=10.231.0
  [[ $n =~ ^[1-9][0-9]?$ ]] && ((n <= MAX_HOSTS)) || die "up: the number of hosts must be 1..$MAX_HOSTS, not '${n}'"
  shift
  while (($#)); do
    case $1 in
      --tag) tag=${2:-}; check_tag "$tag"; shift 2 ;;
      --subnet) subnet=${2:-}; check_subnet "$subnet"; shift 2 ;;
      *) die "up: unknown argument '$1'" ;;
    esac
  done
  if [[ -z $tag ]]; then  # unique per invocation: PID and 32 random bits
    tag=$(printf '%x%08x' $$ "$(od -An -N4 -tu4 /dev/urandom | tr -d ' ')")
    tag=${tag:0:16}
  fi
  mkdir -p "$STATE_ROOT"
  mkdir "$(state_dir "$tag")" 2>/dev/null || die "test bed '$tag' exists already"
  if ip netns list | grep -q "^${PREFIX}${tag}-"; then
    rmdir "$(state_dir "$tag")"
    die "namespaces ${PREFIX}${tag}-* exist already"
  fi
  # Whatever fails or interrupts from here on, nothing half-made stays behind.
  UP_TAG=$tag
  trap 'cmd_down "$UP_TAG" --grace 1 >/dev/null 2>&1 || true' EXIT
  trap 'exit 130' INT
  trap 'exit 143' TERM
  local dir sw
  dir=$(state_dir "$tag")
  echo "$subnet" >"$dir/subnet"
  sw=$(ns_switch "$tag")
  ip netns add "$sw"
  ip -n "$sw" link set lo up
  ip -n "$sw" link add br0 type bridge
  # Flood multicast to every port: no IGMP querier runs here, so snooping could drop it.
  ip -n "$sw" link set br0 type bridge mcast_snooping 0
  ip -n "$sw" link set br0 up
  local k host ns pid
  for ((k = 1; k <= n; k++)); do
    host=h$k ns=$(ns_host "$tag" "$host")
    ip netns add "$ns"
    ip -n "$ns" link set lo up
    # Made inside the switch namespace with the peer end moved straight into the host: no
    # interface of the test bed ever appears in the root namespace.
    ip -n "$sw" link add "$host" type veth peer name "$IFACE" netns "$ns"
    ip -n "$sw" link set "$host" master br0
    ip -n "$sw" link set "$host" up
    ip -n "$ns" addr add "$subnet.$k/24" dev "$IFACE"
    ip -n "$ns" link set "$IFACE" up
    ip -n "$ns" route add 224.0.0.0/4 dev "$IFACE"
    # The holder: a private mount namespace with its own /dev/shm. setsid keeps a Ctrl-C at the
    # terminal from reaching it; `down` ends it by PID.
    setsid ip netns exec "$ns" unshare --mount --propagation private -- sh -c \
      "mount -t tmpfs -o mode=1777,size=256m mocam-$tag-$host-shm /dev/shm && exec sleep infinity" \
      </dev/null >/dev/null 2>&1 &
    # Ready when the sleep runs (after the mount): its PID is then the namespace's only one.
    local deadline=$((SECONDS + 10))
    while :; do
      pid=$(ip netns pids "$ns")
      if [[ $pid =~ ^[0-9]+$ && $(cat "/proc/$pid/comm" 2>/dev/null) == sleep ]]; then break; fi
      ((SECONDS < deadline)) || die "up: the holder of $host did not start (mount of /dev/shm?)"
      sleep 0.05
    done
    echo "$pid" >"$dir/$host.holder"
  done
  echo "$n" >"$dir/hosts"
  cmd_check "$tag" || die "up: the test bed is not as made (above); removed"
  trap - EXIT INT TERM
  echo "$tag"
}

cmd_exec() {
  local tag=${1:-} host=${2:-} pid
  check_bed "$tag"
  check_host "$tag" "$host"
  shift 2
  (($#)) || die "exec: no command"
  pid=$(holder_pid "$tag" "$host")
  # nsenter execs CMD itself (no fork without a PID namespace): the caller's $! is CMD's PID.
  exec nsenter --target "$pid" --mount --net --wd="$PWD" -- "$@"
}

cmd_addr() {
  check_bed "${1:-}"
  check_host "$1" "${2:-}"
  echo "$(<"$(state_dir "$1")/subnet").${2#h}"
}

cmd_hosts() {
  check_bed "${1:-}"
  local n k; n=$(<"$(state_dir "$1")/hosts")
  for ((k = 1; k <= n; k++)); do echo "h$k"; done
}

cmd_pids() {
  check_bed "${1:-}"
  local hosts=()
  if [[ -n ${2:-} ]]; then check_host "$1" "$2"; hosts=("$2"); else mapfile -t hosts < <(cmd_hosts "$1"); fi
  local h
  for h in "${hosts[@]}"; do ip netns pids "$(ns_host "$1" "$h")"; done
}

cmd_shm() {
  check_bed "${1:-}"
  check_host "$1" "${2:-}"
  local pid; pid=$(holder_pid "$1" "$2")
  nsenter --target "$pid" --mount -- ls -A /dev/shm
}

cmd_link() {
  check_bed "${1:-}"
  check_host "$1" "${2:-}"
  [[ ${3:-} == up || ${3:-} == down ]] || die "link: expected up or down, not '${3:-}'"
  local ns; ns=$(ns_host "$1" "$2")
  ip -n "$ns" link set "$IFACE" "$3"
  # Taking the link down deletes every route through it. The kernel puts the subnet's route
  # back with the link (it belongs to the address); the multicast route `up` added it does not,
  # so it is restored here, and the host is again what `up` made (`check` passes).
  if [[ $3 == up ]]; then
    ip -n "$ns" route replace 224.0.0.0/4 dev "$IFACE"
  fi
}

# check TAG: the test bed is what `up` made and has no way off the machine: every host has only
# lo and eth1, an address in the subnet and routes to the subnet and to multicast only; the
# switch has only lo, br0 and the host ports, and no address or route at all. Prints each
# problem; status 1 if there is one.
cmd_check() {
  check_bed "${1:-}"
  local tag=$1 subnet n k ns sw problems=0 links routes
  subnet=$(<"$(state_dir "$tag")/subnet") n=$(<"$(state_dir "$tag")/hosts")
  report() { echo "testbed check $tag: $*" >&2; problems=1; }
  for ((k = 1; k <= n; k++)); do
    ns=$(ns_host "$tag" "h$k")
    links=$(ip -n "$ns" -o link show | awk -F': ' '{sub(/@.*/, "", $2); print $2}' | sort | tr '\n' ' ')
    [[ $links == "$IFACE lo " ]] || report "h$k has interfaces '$links', expected '$IFACE lo'"
    routes=$(ip -n "$ns" -4 route show table all | grep -v '^local \|^broadcast ' |
      awk '{print $1, $2, $3}' | sort | tr '\n' ';')
    [[ $routes == "$subnet.0/24 dev $IFACE;224.0.0.0/4 dev $IFACE;" ]] ||
      report "h$k has routes '$routes', expected $subnet.0/24 and 224.0.0.0/4 on $IFACE only"
    [[ $(ip -n "$ns" -4 -o addr show dev "$IFACE" | awk '{print $4}') == "$subnet.$k/24" ]] ||
      report "h$k: $IFACE does not have exactly $subnet.$k/24"
  done
  sw=$(ns_switch "$tag")
  links=$(ip -n "$sw" -o link show | awk -F': ' '{sub(/@.*/, "", $2); print $2}' | sort | tr '\n' ' ')
  local want="br0 " ; for ((k = 1; k <= n; k++)); do want+="h$k "; done; want+="lo "
  want=$(tr ' ' '\n' <<<"$want" | grep . | sort | tr '\n' ' ')
  [[ $links == "$want" ]] || report "the switch has interfaces '$links', expected '$want'"
  [[ -z $(ip -n "$sw" -4 -o addr show | grep -v ' lo ') ]] || report "the switch has an IPv4 address"
  [[ -z $(ip -n "$sw" -4 route show) ]] || report "the switch has a route"
  return $problems
}

cmd_list() {
  [[ -d $STATE_ROOT ]] || return 0
  local d
  for d in "$STATE_ROOT"/*/; do [[ -d $d ]] && basename "$d"; done
  return 0
}

usage() { sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; }

main() {
  local cmd=${1:-}
  (($#)) && shift
  case $cmd in
    up) require_root; cmd_up "$@" ;;
    down) require_root; (($#)) || die "down: which tag?"; cmd_down "$@" ;;
    exec) require_root; cmd_exec "$@" ;;
    addr) cmd_addr "$@" ;;
    hosts) cmd_hosts "$@" ;;
    pids) require_root; cmd_pids "$@" ;;
    shm) require_root; cmd_shm "$@" ;;
    link) require_root; cmd_link "$@" ;;
    check) require_root; cmd_check "$@" ;;
    list) cmd_list ;;
    -h | --help | help) usage ;;
    *) usage >&2; exit 2 ;;
  esac
}

main "$@"
