#!/usr/bin/env bash
# Issue 14's scoring figure: one robot with the real runswift, libagent and the Python striker
# (behaviours/, behaviour.skill=Striker) in the lockstep simulator, cameras on (vision and
# localisation in the loop), starting in the centre circle facing the opponent goal, the ball
# placed at random (seeded) in the field, an empty goal. A trial scores when the ball's centre
# crosses the opponent goal line between the posts (ground truth); prints each trial's time
# and the count and median. Each trial leaves its localisation log (est<seed>.csv, for
# utils/localisation/loc_eval) and behaviour trace (trace<seed>.txt) in the work folder.
#   tests/behaviour/score_bench.sh [TRIALS (20)] [DURATION s (60)] [FIRST_SEED (1)]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench_lib.sh"
trials="${1:-20}"; duration="${2:-60}"; first="${3:-1}"
bench_workdir score
echo "score_bench: $trials trials of $duration s, seeds $first.., work in $work"
for ((i = first; i < first + trials; i++)); do
  read -r bx by < <(/usr/bin/python3 -c "
import random; r = random.Random($i)
print('%.0f %.0f' % (r.uniform(-2500, 2500), r.uniform(-1800, 1800)))")
  bench_scenario "$work/t$i.scn" "$duration" "$i" 2 "-300 0 0" Striker \
      "--localisation.logfile $work/est$i.csv --behaviour.trace $work/trace$i.txt"
  cat >> "$work/t$i.scn" <<SCN

[ball]
position = $bx $by
SCN
  bench_simulate "t$i" "$i"
  /usr/bin/python3 - "$work/t$i.csv" "$i" "$bx" "$by" <<'PY'
import sys
path, i, bx, by = sys.argv[1:5]
GOAL_X, POST_Y = 3000.0, 700.0   # FieldGeometry.hpp GOAL_LINE_X, GOAL_POST_Y
t_goal = None
for line in open(path):
    if line.startswith('#') or line.startswith('time_us'):
        continue
    f = line.split(',')
    if f[1] == 'ball' and float(f[2]) > GOAL_X and abs(float(f[3])) < POST_Y:
        t_goal = int(f[0]) / 1e6
        break
print("trial %s ball (%s, %s): %s" % (i, bx, by, "scored at %.1f s" % t_goal if t_goal is not None else "no goal"))
PY
done | tee "$work/summary.txt"
/usr/bin/python3 - "$work/summary.txt" "$duration" <<'PY'
import re, statistics, sys
times = [float(m.group(1)) for m in re.finditer(r"scored at ([0-9.]+) s", open(sys.argv[1]).read())]
n = sum(1 for _ in open(sys.argv[1]))
dur = float(sys.argv[2])
# The median over every trial, a miss counting as longer than the run.
allt = sorted(times + [float('inf')] * (n - len(times)))
med = statistics.median(allt) if allt else float('nan')
print("score_bench: %d/%d scored; median time to score %s" % (len(times), n, "%.1f s" % med if med != float('inf') else "> %.0f s" % dur))
PY
