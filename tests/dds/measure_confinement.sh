#!/bin/bash
# Confinement check of the local DDS profile (docs/DDS.md, "Confinement verified").
#
# Two processes exchange 1000 robot states on the local profile; the script compares the
# transmit counter of the external interface over the run with the background over an equal
# interval with nothing running, and lists the UDP sockets the two processes had open.
#
#   tests/dds/measure_confinement.sh BUILD_DIR [INTERFACE] [DOMAIN]
set -euo pipefail
build=${1:?usage: $0 BUILD_DIR [INTERFACE] [DOMAIN]}
iface=${2:-$(ip -o route get 192.0.2.1 2>/dev/null | sed -n 's/.* dev \([^ ]*\).*/\1/p')}
domain=${3:-170}
child=$build/tests/dds_test_child
tx() { cat "/sys/class/net/$1/statistics/tx_packets"; }
now() { date +%s.%N; }

ext0=$(tx "$iface"); lo0=$(tx lo); t0=$(now)
"$child" subscribe --domain "$domain" --robot r1 --count 1000 > /tmp/mocam_confine_sub.$$ &
sub=$!
"$child" publish --domain "$domain" --robot r1 --count 1000 --period-ms 1 --wait-readers 1 \
  > /tmp/mocam_confine_pub.$$ &
pub=$!
sleep 0.6
ss -uanp | grep dds_test_child | awk '{print "  " $4}' | sort > /tmp/mocam_confine_ss.$$ || true
wait $pub; wait $sub
ext1=$(tx "$iface"); lo1=$(tx lo); t1=$(now)
dur=$(echo "$t1 - $t0" | bc)
bg0=$(tx "$iface"); sleep "$dur"; bg1=$(tx "$iface")

echo "publisher:  $(tail -1 /tmp/mocam_confine_pub.$$)"
echo "subscriber: $(tail -1 /tmp/mocam_confine_sub.$$)"
echo "run ${dur} s: $iface tx +$((ext1 - ext0)) packets, lo tx +$((lo1 - lo0))"
echo "background ${dur} s: $iface tx +$((bg1 - bg0)) packets"
echo "UDP sockets of the two processes:"; cat /tmp/mocam_confine_ss.$$
rm -f /tmp/mocam_confine_sub.$$ /tmp/mocam_confine_pub.$$ /tmp/mocam_confine_ss.$$
[ $((ext1 - ext0)) -le $((bg1 - bg0)) ]
