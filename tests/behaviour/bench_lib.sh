# The part score_bench.sh and goalie_bench.sh share (issue 14's behaviour figures): the build to
# measure, a work folder with a snapshot of the behaviours, one robot's scenario file, and the
# lockstep simulator run on it. Sourced, not run:  source "$(dirname "$0")/bench_lib.sh"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${RUNSWIFT_BUILD_DIR:-$root/build}"

# bench_workdir NAME: makes $work (/tmp/rs-NAME.XXXXXX) and copies the checkout's behaviours into
# it. A snapshot: runswift reloads the behaviours when a file changes (§3.3), so an edit in the
# checkout during a run would otherwise change the trials still to come.
bench_workdir() {
  work="$(mktemp -d "/tmp/rs-$1.XXXXXX")"
  cp -r "$root/behaviours" "$work/behaviours"
}

# bench_scenario FILE DURATION SEED PLAYER POSE SKILL EXTRA_ARGS: one red robot with the real
# runswift playing the Python skill SKILL, lockstep clock, cameras on, GameController and team
# communication off (what follows, [ball] and [events], the caller appends).
bench_scenario() {
  cat > "$1" <<SCN
[scenario]
duration = $2
clock = lockstep
cameras = on
seed = $3

[robot]
team = red
player = $4
pose = $5
runswift = start
args = --behaviour.path $work/behaviours --behaviour.skill $6 --gamecontroller.connect false --debug.naoreceiver false --debug.naotransmitter false --debug.log INFO $7
SCN
}

# bench_simulate NAME TRIAL: runs the simulator on $work/NAME.scn, ground truth to $work/NAME.csv,
# runswift's folder $work/runTRIAL. The
# build's own runswift and libagent.so (the simulator's compiled-in defaults name the tree it was
# built in), so a copy of a build can be measured while the tree is rebuilt. A failed run leaves
# its truth short (the caller's verdict) and its output in $work/NAME.out.
bench_simulate() {
  "$build/utils/simulator/simulator" --scenario "$work/$1.scn" --truth "$work/$1.csv" \
      --agent "$build/libagent/core/libagent.so" --runswift "$build/robot/runswift" \
      --run-dir "$work/run$2" > "$work/$1.out" 2>&1 || true
}
