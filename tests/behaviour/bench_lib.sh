# The part score_bench.sh and goalie_bench.sh share (issue 14's behaviour figures): the build to
# measure, a work folder with a snapshot of the behaviours, one robot's scenario file, and the
# lockstep simulator run on it. Sourced, not run:  source "$(dirname "$0")/bench_lib.sh"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${RUNSWIFT_BUILD_DIR:-$root/build}"
# RUNSWIFT_SIM_ARGS: more simulator options for every trial, e.g. "--sim.profile realistic"
# (issue 16's delays, motors and sensors; the default is the ideal profile).
read -r -a sim_args <<< "${RUNSWIFT_SIM_ARGS:-}"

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
# built in), so a copy of a build can be measured while the tree is rebuilt; the config (runswift's
# and the simulator's) is this checkout's, not that of the tree the binaries were built in, which
# another engineer may be editing. A failed run leaves
# its truth short (the caller's verdict) and its output in $work/NAME.out.
bench_simulate() {
  "$build/utils/simulator/simulator" --scenario "$work/$1.scn" --truth "$work/$1.csv" \
      --agent "$build/libagent/core/libagent.so" --runswift "$build/robot/runswift" \
      --source-dir "$root" --config "$root/config/simulator/spl2010.cfg" \
      --run-dir "$work/run$2" ${sim_args[@]+"${sim_args[@]}"} > "$work/$1.out" 2>&1 || true
}
