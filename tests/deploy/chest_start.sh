#!/usr/bin/env bash
# The chest-button start in the simulator (issue 19; §3.1.1, §6.13): with runswift not started,
# three chest clicks make libagent start it through its own command runner and the robot
# image's start-runswift, and the robot stands on runswift's commands; two clicks start nothing.
#   chest_start.sh SIMULATOR SOURCE_DIR
set -euo pipefail
sim="$1" src="$2"
T="$(mktemp -d "${TMPDIR:-/tmp}/rs-chest.XXXXXX")"
trap 'rm -rf "$T"' EXIT
fail() {
  echo "FAIL: $*"
  sed 's/^/    | /' "$T/out"
  exit 1
}
scn="$src/tests/deploy/chest_start.scn"

"$sim" --scenario "$scn" --run-dir "$T/three" > "$T/out" 2>&1 || fail "the simulator failed"
cat "$T/out"
line="$(grep -o "t = [0-9.]* s: robot0's runswift (pid [0-9]*, started by libagent) has control" "$T/out")" ||
  fail "libagent did not start a runswift that took control"
at="$(sed 's/^t = \([0-9.]*\) s:.*/\1/' <<< "$line")"
pid="$(sed 's/.*(pid \([0-9]*\),.*/\1/' <<< "$line")"
# After the third click (1.4-1.5 s), and with at least 4 s left to stand on runswift's commands (its
# boot takes wall time, in which lockstep follows its Motion thread: 2.9-3.9 s here, later under TSan).
/usr/bin/python3 -c "import sys; t = float(sys.argv[1]); sys.exit(0 if 1.5 <= t <= 8.0 else 1)" "$at" ||
  fail "runswift took control at $at s, not between 1.5 and 8 s"
grep -q "^  robot0: standing .*; libagent Runswift, [0-9]* commands forwarded, .*; runswift started by libagent (chest button), pid $pid$" "$T/out" ||
  fail "the robot is not standing under runswift started by libagent"
forwarded="$(sed -n 's/.*libagent Runswift, \([0-9]*\) commands forwarded.*/\1/p' "$T/out")"
[ "$forwarded" -ge 300 ] || fail "only $forwarded of runswift's commands reached the joints (3 s would be 300)"
# The image's script started it: its pid file, its log, the same pid.
[ "$(cat "$T/three/robot0/runswift.pid")" = "$pid" ] || fail "start-runswift's pid file does not name pid $pid"
grep -q "^runswift ran for" "$T/three/robot0/runswift.out" || fail "runswift's output (start-runswift's log) has no clean end"
# Stopped with the simulator (a zombie until init reaps it is stopped: it is no child of ours).
running() { [ -e "/proc/$1" ] && ! grep -q '^[0-9]* (.*) Z' "/proc/$1/stat" 2> /dev/null; }
for i in $(seq 20); do running "$pid" || break; sleep 0.1; done
! running "$pid" || fail "runswift pid $pid outlived the simulator"

# Two clicks are not three: nothing starts (libagent toggles limp instead, §6.13).
grep -v "^1.4 press" "$scn" > "$T/two.scn"
"$sim" --scenario "$T/two.scn" --run-dir "$T/two" > "$T/out" 2>&1 || fail "the simulator failed (two clicks)"
grep -q "runswift never started (no three clicks)" "$T/out" || fail "two clicks started runswift"
[ ! -e "$T/two/robot0/runswift.pid" ] || fail "two clicks ran start-runswift"
echo "ok: three clicks started runswift through libagent and start-runswift (control at $at s, $forwarded commands, standing); two did not"
