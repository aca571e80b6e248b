#!/usr/bin/env bash
# nao_sync against a stand-in robot (issue 19, ctest -L deploy): Debian's sshd on a loopback
# port with host and user keys made here, logging in as the current user; the robot's / is a
# temporary folder (nao_sync --root), so /home/nao is <tmp>/robot/home/nao. The stand-in runs
# this machine's x86_64 build (--arch x86_64); the Geode build is refused by the same check
# that refuses this one for a real robot.
#
#   deploy_test.sh CASE SOURCE_DIR BUILD_DIR
#   CASE: push | reload | image | restart | refuse
# Exit 77 (ctest SKIP_RETURN_CODE) only when sshd is not installed.
set -euo pipefail
case_name="$1" src="$2" build="$3"
sync="$src/bin/nao_sync"
sshd=/usr/sbin/sshd
if [ ! -x "$sshd" ]; then
  echo "SKIP: $sshd is not installed (Debian: openssh-server; bin/setup installs it)"
  exit 77
fi
for tool in rsync ssh ssh-keygen; do
  command -v "$tool" > /dev/null || { echo "FAIL: $tool is not installed (bin/debian-packages.txt)"; exit 1; }
done

T="$(mktemp -d "${TMPDIR:-/tmp}/rs-deploy-$case_name.XXXXXX")"
rs_pid=""
cleanup() {
  if [ -n "$rs_pid" ]; then
    kill -9 "$rs_pid" 2> /dev/null || true
    wait "$rs_pid" 2> /dev/null || true
  fi
  [ -f "$T/sshd.pid" ] && kill "$(cat "$T/sshd.pid")" 2> /dev/null || true
  rm -rf "$T"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  exit 1
}

# --- The stand-in robot --------------------------------------------------------------------
ssh-keygen -q -t ed25519 -N '' -f "$T/host_key" -C stand-in-robot
ssh-keygen -q -t ed25519 -N '' -f "$T/id" -C nao_sync-test
cp "$T/id.pub" "$T/authorized_keys"
chmod 600 "$T/authorized_keys"
me="$(id -un)"
# sshd run by root wants its privilege-separation folder.
[ "$(id -u)" -ne 0 ] || mkdir -p /run/sshd
port=""
for attempt in 1 2 3 4 5; do
  port="$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
  cat > "$T/sshd_config" <<EOF
Port $port
ListenAddress 127.0.0.1
HostKey $T/host_key
PidFile $T/sshd.pid
AuthorizedKeysFile $T/authorized_keys
AllowUsers $me
PermitRootLogin prohibit-password
PubkeyAuthentication yes
PasswordAuthentication no
KbdInteractiveAuthentication no
UsePAM no
StrictModes no
UseDNS no
PrintMotd no
LogLevel ERROR
EOF
  "$sshd" -f "$T/sshd_config" -E "$T/sshd.log"
  for i in $(seq 50); do
    [ -s "$T/sshd.pid" ] && break
    sleep 0.1
  done
  [ -s "$T/sshd.pid" ] && break
done
[ -s "$T/sshd.pid" ] || fail "sshd did not start: $(cat "$T/sshd.log" 2> /dev/null)"
echo "[127.0.0.1]:$port $(cut -d' ' -f1,2 "$T/host_key.pub")" > "$T/known_hosts"
robot="$T/robot"
mkdir -p "$robot"
ssh_args=(-u "$me" -p "$port" -i "$T/id" -o BatchMode=yes -o StrictHostKeyChecking=yes
          -o UserKnownHostsFile="$T/known_hosts" -o IdentitiesOnly=yes -o LogLevel=ERROR)
# nao_sync to the stand-in: `nao_sync_to ROOT FLAGS...`, output in $T/out.
nao_sync_to() {
  local root="$1"
  shift
  "$sync" "${ssh_args[@]}" --root "$root" --arch x86_64 -b "$build" "$@" 127.0.0.1 > "$T/out" 2>&1
}
show() { sed 's/^/    | /' "$T/out"; }
home="$robot/home/nao"

# The behaviours to upload: a copy of the checkout's, so the test may edit it.
cp -r "$src/behaviours" "$T/behaviours"
find "$T/behaviours" -name __pycache__ -prune -exec rm -rf {} +

case "$case_name" in
push)
  nao_sync_to "$robot" -a -d --behaviours "$T/behaviours" || { show; fail "nao_sync -a -d failed"; }
  show
  # Where the robot expects each file (runswift's and libagent's defaults, §3.3, App E).
  # The build's binaries, without their debug information.
  [ -x "$home/bin/runswift" ] || fail "runswift is not executable in /home/nao/bin on the robot"
  [ "$("$home/bin/runswift" --version)" = "$("$build/robot/runswift" --version)" ] ||
    fail "/home/nao/bin/runswift is not the build's runswift"
  objcopy --strip-debug "$build/libagent/core/libagent.so" "$T/libagent.so"
  cmp "$T/libagent.so" "$home/naoqi/lib/libagent.so" || fail "libagent.so did not land in /home/nao/naoqi/lib"
  [ "$(stat -c %s "$home/bin/runswift")" -lt "$(stat -c %s "$build/robot/runswift")" ] || true
  diff -r "$T/behaviours" "$home/data/behaviours" || fail "the behaviours differ on the robot"
  cmp "$src/config/runswift.cfg" "$home/data/runswift.cfg" || fail "runswift.cfg did not land in /home/nao/data"
  for f in pos/getupFront.pos vision/bhuman2009.ctable; do
    cmp "$src/config/$f" "$home/data/$f" || fail "config/$f did not land in /home/nao/data/$f"
  done
  [ ! -e "$home/data/simulator" ] && [ ! -e "$home/data/gamecontroller" ] ||
    fail "the workstation's config (simulator/, gamecontroller/) went to the robot"
  ls "$home/lib/" | grep -q '^libflite_cmu_us_kal' || fail "flite's voice did not land in /home/nao/lib"
  # It says exactly what it copied: every file on the robot, each once.
  on_robot="$(cd "$robot" && find . -type f | sed 's|^\.||' | sort)"
  said="$(sed -n "s|^  copied  $robot||p" "$T/out" | sort)"
  [ "$on_robot" = "$said" ] || { diff <(echo "$on_robot") <(echo "$said") || true; fail "what nao_sync said it copied is not what is on the robot"; }
  n="$(echo "$on_robot" | wc -l)"
  grep -q "^nao_sync: $n file(s) copied, 0 removed$" "$T/out" || fail "the count of $n files is not printed"
  grep -q "^nao_sync: runswift commit [0-9a-f]\{40\} (\(clean\|dirty\) tree), libagent.so commit" "$T/out" ||
    fail "the commits of runswift and libagent.so are not printed"
  # A second run copies nothing.
  nao_sync_to "$robot" -a -d --behaviours "$T/behaviours" || { show; fail "the second nao_sync -a -d failed"; }
  grep -q '^  copied ' "$T/out" && { show; fail "the second run copied files again"; }
  grep -q "^nao_sync: nothing to copy: the robot is up to date$" "$T/out" || { show; fail "the second run did not say it copied nothing"; }
  # -s: one behaviour changed, one removed: exactly those.
  echo "# changed" >> "$T/behaviours/registry.py"
  victim="$(cd "$T/behaviours" && find . -name '*.py' ! -name registry.py | sort | head -1)"
  rm "$T/behaviours/$victim"
  nao_sync_to "$robot" -s --behaviours "$T/behaviours" || { show; fail "nao_sync -s failed"; }
  show
  [ "$(grep -c '^  copied ' "$T/out")" -eq 1 ] && grep -q "^  copied  $home/data/behaviours/registry.py$" "$T/out" ||
    fail "-s should have copied registry.py alone"
  grep -q "^  removed $home/data/behaviours/${victim#./}$" "$T/out" || fail "-s did not remove $victim"
  [ ! -e "$home/data/behaviours/$victim" ] || fail "$victim is still on the robot"
  # A dry run copies nothing.
  echo "# again" >> "$T/behaviours/registry.py"
  nao_sync_to "$robot" -s -n --behaviours "$T/behaviours" || { show; fail "nao_sync -s -n failed"; }
  grep -q "^  copied  $home/data/behaviours/registry.py$" "$T/out" || fail "-n does not say what it would copy"
  cmp -s "$T/behaviours/registry.py" "$home/data/behaviours/registry.py" && fail "-n copied"
  echo "ok: -a -d landed $n files where the robot expects them, said so, and a second run copied nothing; -s and -n"
  ;;

reload)
  # A probe skill whose body action the test changes (as tests/behaviour/reload_test.cpp).
  probe() {
    printf '%s\n' "from command import Body, Command" "ACTION = '$1'" "class Probe:" \
      "    def tick(self, world):" "        return Command(body=Body(ACTION, 10, 0, 0))" > "$T/behaviours/probe.py"
  }
  printf '\nfrom probe import Probe\nSKILLS["Probe"] = Probe\n' >> "$T/behaviours/registry.py"
  probe WALK
  nao_sync_to "$robot" -a -d --behaviours "$T/behaviours" || { show; fail "nao_sync -a -d failed"; }
  # runswift from the robot's home, offline; no thread that sends (nothing leaves loopback).
  "$home/bin/runswift" --config-dir "$home/data" --robot testbot --touch Null --effector Null --camera none \
    --debug.log INFO --debug.logpath "$T/log" --speech.output log --debug.shutdowntime 60 \
    --debug.naotransmitter false --debug.naoreceiver false --debug.offnaotransmitter false \
    --gamecontroller.connect false --network.field false \
    --behaviour.path "$home/data/behaviours" --behaviour.skill Probe > "$T/runswift.out" 2>&1 &
  rs_pid=$!
  wait_log() {  # wait_log TEXT: up to 20 s for behaviour.log to hold TEXT
    for i in $(seq 200); do
      grep -q "$1" "$T/log/behaviour.log" 2> /dev/null && return 0
      kill -0 "$rs_pid" 2> /dev/null || { cat "$T/runswift.out"; fail "runswift ended"; }
      sleep 0.1
    done
    cat "$T/runswift.out"; cat "$T/log/behaviour.log" 2> /dev/null || true
    fail "behaviour.log never said '$1'"
  }
  wait_log "body WALK"
  probe SLOW
  nao_sync_to "$robot" -s --behaviours "$T/behaviours" || { show; fail "nao_sync -s failed"; }
  show
  grep -q "^  copied  $home/data/behaviours/probe.py$" "$T/out" || fail "-s did not copy probe.py"
  wait_log "body SLOW"
  kill -0 "$rs_pid" || fail "runswift did not survive the reload"
  echo "ok: nao_sync -s while runswift ran from the robot's home: the behaviour was reloaded (WALK -> SLOW)"
  ;;

image)
  nao_sync_to "$robot" -x --behaviours "$T/behaviours" || { show; fail "nao_sync -x failed"; }
  show
  (cd "$src/image" && find . -type f) | while read -r f; do
    cmp "$src/image/$f" "$robot/${f#./}" || fail "image/${f#./} did not land at /${f#./}"
  done
  for s in start-runswift flash-all flash-chestboard-wrapper; do
    [ -x "$home/bin/$s" ] || fail "/home/nao/bin/$s is not executable on the robot"
  done
  [ -f "$home/bin/runswift" ] && [ -f "$home/naoqi/lib/libagent.so" ] && [ -f "$home/data/runswift.cfg" ] ||
    fail "-x did not copy what -a and -d copy"
  # Every /home/nao path the image's files and runswift's defaults name is on the robot.
  paths="$( (grep -ho '/home/nao/[A-Za-z0-9_./-]*' "$src/image/etc/inittab" "$home/naoqi/preferences/autoload.ini" \
             "$home/data/libagent.cfg"; "$build/robot/runswift" --help | grep -o '/home/nao/[A-Za-z0-9_./-]*') | sort -u)"
  for p in $paths; do
    [ -e "$robot$p" ] || fail "$p is named by the image or runswift's defaults but is not on the robot"
  done
  echo "checked: $(echo $paths)"
  # The image's start script, as libagent and nao_sync -r run it: one runswift, its pid recorded.
  export RUNSWIFT_PIDFILE="$T/runswift.pid" RUNSWIFT_LOG="$T/runswift.out"
  safe=(--touch Null --effector Null --camera none --speech.output log --debug.logpath "$T/log"
        --debug.naotransmitter false --debug.naoreceiver false --debug.offnaotransmitter false
        --gamecontroller.connect false --network.field false --transmitter.address 127.255.255.255
        --debug.shutdowntime 30 --robot testbot)
  "$home/bin/start-runswift" "${safe[@]}" &
  for i in $(seq 100); do [ -s "$RUNSWIFT_PIDFILE" ] && break; sleep 0.05; done
  rs_pid="$(cat "$RUNSWIFT_PIDFILE")"
  sleep 0.5
  cmdline="$(tr '\0' ' ' < "/proc/$rs_pid/cmdline")"
  for want in "$home/bin/runswift " "--config-dir $home/data " "--behaviour.path $home/data/behaviours " \
              "--motion.path $home/data/pos " "--touch Null "; do
    grep -qF -e "$want" <<< "$cmdline" || fail "start-runswift's runswift lacks '$want': $cmdline"
  done
  if "$home/bin/start-runswift" "${safe[@]}" 2> "$T/second"; then fail "start-runswift started a second runswift"; fi
  grep -q "already running (pid $rs_pid" "$T/second" || fail "the second start did not say why: $(cat "$T/second")"
  "$home/bin/start-runswift" --restart "${safe[@]}" 2> "$T/restart" &
  for i in $(seq 100); do
    new="$(cat "$RUNSWIFT_PIDFILE")"
    [ "$new" != "$rs_pid" ] && break
    sleep 0.1
  done
  [ "$new" != "$rs_pid" ] || fail "--restart did not start a new runswift"
  kill -0 "$rs_pid" 2> /dev/null && fail "--restart left the old runswift running"
  rs_pid="$new"
  kill -0 "$rs_pid" || fail "the restarted runswift is not running"
  kill -TERM "$rs_pid"
  echo "ok: -x installed image/ where it belongs; start-runswift starts one runswift and --restart replaces it"
  ;;

restart)
  # nao_sync -r: NaoQi's restart (here a marker file) when libagent.so was copied, then runswift
  # through the image's start-runswift --restart. The stand-in's start-runswift.conf keeps that
  # runswift offline (no sending thread, network.field=false over the image's field.cfg) and its
  # pid file in this test's folder.
  mkdir -p "$home/data"
  {
    echo "RUNSWIFT_PIDFILE=$T/runswift.pid"
    echo "RUNSWIFT_LOG=$T/runswift.out"
    echo "RUNSWIFT_ARGS=\"--robot testbot --touch Null --effector Null --camera none --speech.output log --debug.logpath $T/log --debug.naotransmitter false --debug.naoreceiver false --debug.offnaotransmitter false --gamecontroller.connect false --network.field false --transmitter.address 127.255.255.255 --debug.shutdowntime 60\""
  } > "$home/data/start-runswift.conf"
  started() {  # started OLD_PID: waits up to 20 s for another runswift in the pid file; sets rs_pid
    for i in $(seq 200); do
      if [ -s "$T/runswift.pid" ]; then
        p="$(cat "$T/runswift.pid")"
        if [ "$p" != "$1" ] && tr '\0' ' ' < "/proc/$p/cmdline" 2> /dev/null | grep -qF -e "$home/bin/runswift "; then
          rs_pid="$p"
          return 0
        fi
      fi
      sleep 0.1
    done
    return 1
  }
  nao_sync_to "$robot" -x -r --naoqi-restart "touch $T/naoqi-restarted" --behaviours "$T/behaviours" ||
    { show; fail "nao_sync -x -r failed"; }
  show
  [ -e "$T/naoqi-restarted" ] || fail "-r did not restart NaoQi after copying libagent.so"
  grep -qF -e "nao_sync: restarting NaoQi (touch $T/naoqi-restarted): libagent.so changed" "$T/out" ||
    fail "-r did not say it restarted NaoQi"
  started "" || fail "-r did not start runswift: $(cat "$T/runswift.out" 2> /dev/null)"
  first="$rs_pid"
  tr '\0' ' ' < "/proc/$first/cmdline" | grep -qF -e "--touch Null" || fail "runswift lacks the stand-in's arguments"
  # Behaviours only: runswift restarted, NaoQi not (libagent.so unchanged).
  rm "$T/naoqi-restarted"
  echo "# changed" >> "$T/behaviours/registry.py"
  nao_sync_to "$robot" -s -r --naoqi-restart "touch $T/naoqi-restarted" --behaviours "$T/behaviours" ||
    { show; fail "nao_sync -s -r failed"; }
  show
  started "$first" || fail "-s -r did not restart runswift"
  [ ! -e "$T/naoqi-restarted" ] || fail "-s -r restarted NaoQi although libagent.so did not change"
  for i in $(seq 50); do [ -e "/proc/$first" ] || break; sleep 0.1; done
  [ ! -e "/proc/$first" ] || grep -q '^[0-9]* (.*) Z' "/proc/$first/stat" || fail "the first runswift ($first) is still running"
  echo "ok: -r restarted NaoQi after a new libagent.so and runswift each time (pid $first, then $rs_pid)"
  ;;

refuse)
  # This machine's build is not the Nao V3's: refused, nothing copied.
  if "$sync" "${ssh_args[@]}" --root "$robot" -b "$build" -a 127.0.0.1 > "$T/out" 2>&1; then fail "the x86_64 build was not refused"; fi
  show
  grep -q "refusing $build/robot/runswift: it is x86_64, the robot runs i386" "$T/out" || fail "no clear reason for the wrong architecture"
  [ -z "$(ls -A "$robot")" ] || fail "something was copied"
  # A runswift and a libagent.so whose shared-block layouts differ.
  mkdir -p "$T/odd/robot" "$T/odd/libagent/core"
  cp "$build/robot/runswift" "$T/odd/robot/"
  /usr/bin/python3 - "$build/libagent/core/libagent.so" "$T/odd/libagent/core/libagent.so" <<'EOF'
import re, sys
data = open(sys.argv[1], "rb").read()
stamp = re.search(rb"runswift-block-layout v(\d+) ", data)
new = str(int(stamp.group(1)) % 9 + 1).encode()   # another version, the same length
data = data.replace(stamp.group(0), b"runswift-block-layout v" + new + b" ")
open(sys.argv[2], "wb").write(data)
EOF
  if "$sync" "${ssh_args[@]}" --root "$robot" --arch x86_64 -b "$T/odd" -a 127.0.0.1 > "$T/out" 2>&1; then fail "the mismatched pair was not refused"; fi
  show
  grep -q "refusing the pair: runswift uses v[0-9]* [0-9]* bytes and libagent.so v[0-9]* [0-9]* bytes" "$T/out" || fail "no clear reason for the layout mismatch"
  [ -z "$(ls -A "$robot")" ] || fail "something was copied"
  # Bad command lines: exit 2 and a message naming what is wrong.
  expect_error() {  # expect_error TEXT ARGS...
    local text="$1"
    shift
    if "$sync" "$@" > "$T/out" 2>&1; then fail "nao_sync $* succeeded"; else rc=$?; fi
    [ "$rc" -eq 2 ] || { show; fail "nao_sync $* exited $rc, not 2"; }
    grep -qF -e "$text" "$T/out" || { show; fail "nao_sync $*: no '$text'"; }
  }
  expect_error "unknown flag '-q'" -q nao1
  expect_error "unknown option '--robot'" --robot nao1
  expect_error "which robot?" -a
  expect_error "nothing to do" nao1
  expect_error "'nao@nao1' is not a robot name or address" -s nao@nao1
  expect_error "-p: '70000' is not a port" -s -p 70000 nao1
  expect_error "--arch must be i386" -s --arch arm nao1
  expect_error "one robot at a time" -s nao1 nao2
  expect_error "-b needs a value" -a -b
  # A robot that does not answer.
  closed="$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
  expect_error "cannot reach 127.0.0.1 (user $me, port $closed" "${ssh_args[@]/$port/$closed}" --arch x86_64 -b "$build" -s 127.0.0.1
  echo "ok: a wrong architecture, a layout mismatch, bad arguments and an unreachable robot are refused with their reasons"
  ;;
*) fail "unknown case '$case_name'" ;;
esac
