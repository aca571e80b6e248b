#!/usr/bin/env bash
# Issue 14's goalie figure: penalty-shootout style shots at the real runswift playing the Python
# goalie in its shoot-out mode (behaviours/, behaviour.skill=PenaltyKeeper: it keeps its box)
# in the lockstep simulator, cameras on. The keeper (red player 1) starts in its goal mouth; the
# ball lies on the penalty mark (-1200, 0) (digest: MARKER_CENTER_X) for SHOT_AT s, so the
# keeper can find it and take its place, then a 'ball' event shoots it at a seeded point of the
# goal mouth (|y| <= 600 of the posts' 700) at a seeded speed that reaches the goal line. A
# shot is saved when the ball's centre has not crossed the goal line between the posts within
# 8 s (ground truth). Prints each shot and the saves. Each trial leaves the behaviour trace (trace<seed>.txt) and truth in the work folder.
#   tests/behaviour/goalie_bench.sh [TRIALS (20)] [FIRST_SEED (1)]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench_lib.sh"
trials="${1:-20}"; first="${2:-1}"
shot_at=12
bench_workdir goalie
echo "goalie_bench: $trials shots, seeds $first.., work in $work"
for ((i = first; i < first + trials; i++)); do
  read -r ty speed vx vy < <(/usr/bin/python3 -c "
import math, random; r = random.Random(1000 + $i)
ty = r.uniform(-600, 600); speed = r.uniform(1300, 2000)
dx, dy = -3000 - (-1200), ty - 0; d = math.hypot(dx, dy)
print('%.0f %.0f %.0f %.0f' % (ty, speed, speed * dx / d, speed * dy / d))")
  bench_scenario "$work/g$i.scn" $((shot_at + 8)) "$i" 1 "-2700 0 0" PenaltyKeeper \
      "--behaviour.trace $work/trace$i.txt"
  cat >> "$work/g$i.scn" <<SCN

[ball]
position = -1200 0

[events]
$shot_at ball -1200 0 $vx $vy
SCN
  bench_simulate "g$i" "$i"
  /usr/bin/python3 - "$work/g$i.csv" "$i" "$ty" "$speed" "$shot_at" <<'PY'
import sys
path, i, ty, speed, shot_at = sys.argv[1:6]
GOAL_X, POST_Y = -3000.0, 700.0   # red's own goal line and posts (FieldGeometry.hpp)
goal = None; keeper = None
for line in open(path):
    if line.startswith('#') or line.startswith('time_us'):
        continue
    f = line.split(',')
    t = int(f[0]) / 1e6
    if f[1] == 'robot0' and keeper is None and t >= float(shot_at):
        keeper = (float(f[2]), float(f[3]))
    if f[1] == 'ball' and t >= float(shot_at) and float(f[2]) < GOAL_X and abs(float(f[3])) < POST_Y:
        goal = t - float(shot_at)
        break
where = "goalie at (%.0f, %.0f)" % keeper if keeper else "goalie ?"
print("shot %s at y %s, %s mm/s, %s: %s" % (i, ty, speed, where,
      "GOAL after %.1f s" % goal if goal is not None else "saved"))
PY
done | tee "$work/summary.txt"
saved=$(grep -c "saved$" "$work/summary.txt" || true)
echo "goalie_bench: $saved/$trials saved"
