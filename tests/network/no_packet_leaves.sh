#!/usr/bin/env bash
# Issue 22: no packet leaves this machine. Runs, under strace (every process and thread they
# start, -f), what sends packets in this project:
#   1. bin/play's scenario (config/simulator/scenarios/match.scn, halves shortened, cameras off): six robots,
#      the simulator's GameController and the return packets; and a single robot walking;
#   2. getup.scn shortened: two robots, two runswifts hearing each other's team packets;
#   3. runswift as the README runs it by hand (its own defaults) with gc_sender (its defaults)
#      refereeing it;
# then reads every sendto/sendmsg/sendmmsg/connect the kernel was asked for and fails on any
# IPv4 destination outside 127.0.0.0/8 or IPv6 destination other than ::1. It also fails when
# the trace shows no team packet at all (the tracing itself would then be broken).
#   no_packet_leaves.sh SIMULATOR RUNSWIFT GC_SENDER SOURCE_DIR
set -euo pipefail
sim="$1" runswift="$2" gc_sender="$3" src="$4"
command -v strace > /dev/null || { echo "strace is not installed (bin/debian-packages.txt)"; exit 1; }
work="$(mktemp -d "${TMPDIR:-/tmp}/rs-nopacket.XXXXXX")"
trap 'rm -rf "$work"' EXIT
trace() {  # trace NAME COMMAND...
  local name="$1"; shift
  strace -f -qq --seccomp-bpf -e trace=sendto,sendmsg,sendmmsg,connect -e signal=none \
    -o "$work/$name.trace" "$@" > "$work/$name.out" 2>&1 || {
      echo "FAIL: $name exited non-zero:"; tail -n 30 "$work/$name.out"; exit 1; }
}

# Cameras off: rendering sends nothing, and six robots' cameras (match.scn renders them since
# issue 15) under strace took this test past its 5 minutes in the TSan build (issue 23).
trace play "$sim" --scenario "$src/config/simulator/scenarios/match.scn" --half 5 --cameras off \
  --run-dir "$work/play" --tag "np$$a"
trace walk "$sim" --scenario "$src/config/simulator/scenarios/walk.scn" --duration 4 \
  --run-dir "$work/walk" --tag "np$$c"
trace getup "$sim" --scenario "$src/config/simulator/scenarios/getup.scn" --duration 3 \
  --run-dir "$work/getup" --tag "np$$b"
cat > "$work/game.gcs" << 'GCS'
teams 19 1
players 3
state READY
at 1 state SET
at 2 state PLAYING
at 3 end
GCS
trace byhand bash -c "
  '$runswift' --config-dir '$src/config' --touch Null --effector Null --camera none \
    --motion.path '$src/config/pos' --debug.logpath '$work/byhand' --speech.output none \
    --debug.shutdowntime 5 & rs=\$!
  sleep 0.5; '$gc_sender' --script '$work/game.gcs'; wait \$rs"

# off_loopback TRACE: the lines of a trace that address anything but loopback.
off_loopback() {
  { grep -E 'sin_addr=inet_addr\("' "$1" | grep -vE 'sin_addr=inet_addr\("127\.' || true
    grep -E 'inet_pton\(AF_INET6, "' "$1" | grep -vE 'inet_pton\(AF_INET6, "(::1|::ffff:127\.[0-9.]+)"' || true; }
}
# The check itself must catch what it is for: strace's own lines for a team packet to the
# robot's broadcast address and an IPv6 one are flagged, a loopback one is not.
cat > "$work/selfcheck" << 'TRACE'
123 sendto(7, "RSwt", 64, 0, {sa_family=AF_INET, sin_port=htons(13371), sin_addr=inet_addr("192.168.0.255")}, 16) = 64
124 sendto(8, "x", 1, 0, {sa_family=AF_INET6, sin6_port=htons(3838), sin6_flowinfo=htonl(0), inet_pton(AF_INET6, "fe80::1", &sin6_addr), sin6_scope_id=0}, 28) = 1
125 sendto(7, "RSwt", 64, 0, {sa_family=AF_INET, sin_port=htons(13371), sin_addr=inet_addr("127.255.255.255")}, 16) = 64
TRACE
[ "$(off_loopback "$work/selfcheck" | wc -l)" -eq 2 ] || { echo "FAIL: the trace check misses off-loopback sends"; exit 1; }

status=0
for t in "$work"/*.trace; do
  name="$(basename "$t" .trace)"
  total=$(grep -c 'inet_addr\|inet_pton' "$t" || true)
  bad=$(off_loopback "$t")
  # Team packets ("RSTM", TeamPacket.hpp) to the loopback broadcast: on 13371 by runswift's
  # default, on the simulation's own port in the simulator (Simulation.cpp: freeUdpPorts).
  team=$(grep -cE '"RSTM.*inet_addr\("127\.255\.255\.255"\)' "$t" || true)
  echo "$name: $total addressed sends/connects, $team team packets to 127.255.255.255"
  if [ -n "$bad" ]; then
    echo "FAIL: $name sent beyond loopback:"; printf '%s\n' "$bad" | head -n 20
    status=1
  fi
  if [ "$team" -eq 0 ]; then
    echo "FAIL: $name: no team packet in the trace (is the transmitter running? is strace tracing?)"
    status=1
  fi
done
exit $status
