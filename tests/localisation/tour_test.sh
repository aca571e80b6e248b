#!/bin/bash
# Issue 13's lockstep scenario test: the whole-field tour (loc_tour_field.scn, behaviour Tour)
# for 40 simulated seconds with the real runswift, libagent.so and simulator, perception from
# ground truth with its calibrated noise and dropout (--perfect, so the test takes seconds), and
# loose bounds on loc_eval's figures: converged, RMSE under 200 mm, nothing above 500 mm.
# The rendered-camera figures are the benchmarks' (utils/localisation/README.md).
#   tour_test.sh BUILD_DIR SOURCE_DIR PYTHON
set -euo pipefail
build=$1 src=$2 python=$3
out=$(mktemp -d /tmp/rs-loc-tour-test.XXXXXX)
trap 'rm -rf "$out"' EXIT
RUNSWIFT_BUILD_DIR=$build "$python" "$src/utils/localisation/run_tour.py" \
  --scenario "$src/config/simulator/scenarios/loc_tour_field.scn" --duration 40 --out "$out" \
  -- --perfect --lockstep-timeout-ms 60000 > "$out/run.txt" 2>&1 || { cat "$out/run.txt"; exit 1; }
cat "$out/run.txt" | tail -8
line=$(grep "position RMSE" "$out/run.txt") || { echo "FAIL: never converged"; exit 1; }
rmse=$(sed -E 's/.*position RMSE ([0-9.]+) mm.*/\1/' <<<"$line")
above=$(grep "above 500 mm" "$out/run.txt" | sed -E 's/.*: ([0-9.]+) %.*/\1/')
awk -v r="$rmse" -v a="$above" 'BEGIN {
  if (r + 0 >= 200) { print "FAIL: position RMSE " r " mm (bound 200)"; exit 1 }
  if (a + 0 > 0) { print "FAIL: " a " % of the estimates above 500 mm"; exit 1 }
  print "ok: RMSE " r " mm, " a " % above 500 mm" }'
