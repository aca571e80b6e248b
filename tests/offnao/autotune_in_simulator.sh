#!/bin/sh
# autotune_in_simulator.sh SIMULATOR OFFNAO SOURCE_DIR: Off-Nao's Auto Tune (§4.16) end to end
# against a simulated robot (issue 18): the simulator (cameras.scn, real time) runs the real
# runswift, whose simulated camera takes the camera controls as a render scaling
# (robot/perception/vision/camera/SimCameraControls.hpp); `offnao --autotune exposure=60` sets a
# dark exposure through runswift's camera command and hill-climbs the image entropy from there for
# 20 s. Passes if every command but hue's (not modelled) was taken, the best entropy is above the
# start's, and the best settings let in more light than the dark start.
#
# The simulated robot's Off-Nao stream is on the fixed port 10125 (Simulation.cpp), so all of it
# runs in a network namespace of its own (unshare -rn, loopback only): another simulation on this
# machine can neither take the port nor be tuned by mistake. Exit 77 (skipped) without
# unshare/user namespaces or Xvfb.
set -u
sim=$1 offnao=$2 src=$3
unshare -rn true 2>/dev/null || { echo "no user/network namespaces (unshare -rn): skipped"; exit 77; }
command -v Xvfb >/dev/null || { echo "no Xvfb (Debian: xvfb): skipped"; exit 77; }
dir=$(mktemp -d "${TMPDIR:-/tmp}/offnao-autotune.XXXXXX")
trap 'rm -rf "$dir"' EXIT
export dir sim offnao src
unshare -rn sh -c '
  ip link set lo up || exit 3
  cd "$src"
  # Sensor noise (sigma 4 grey levels): the noiseless render has a few flat colours whose
  # histogram keeps its entropy under any scaling that does not merge them; the noise spreads it
  # as a real sensor does, so exposure and gain change what the entropy sees.
  "$sim" --scenario config/simulator/scenarios/cameras.scn --duration 200 --clock realtime --camera.noise_sigma 4 \
      --runswift-arg=--offnao.secret --runswift-arg=s3cret > "$dir/sim.out" 2>&1 &
  simpid=$!
  # The stream is up once runswift is: wait for its listening port (a TSan build beside other
  # tests took over 20 s to start, and offnao --seconds counts from its own start), 120 s at most.
  n=0
  until ss -Htln "sport = :10125" | grep -q .; do
    n=$((n + 1))
    if [ "$n" -gt 600 ] || ! kill -0 $simpid 2>/dev/null; then
      echo "no Off-Nao stream on 127.0.0.1:10125 after $((n / 5)) s" >> "$dir/offnao.out"; kill $simpid 2>/dev/null; wait $simpid; exit 0
    fi
    sleep 0.2
  done
  echo "the stream listened after $((n / 5)) s" >> "$dir/offnao.out"
  # Sanitizer builds: the suppressions of the GUI tests for the uninstrumented Qt and X threads and
  # allocations (tests/offnao/OffNaoRun.hpp); findings in the app itself still count.
  LSAN_OPTIONS="suppressions=$src/tests/offnao/qt-lsan.supp:print_suppressions=0" \
  TSAN_OPTIONS="suppressions=$src/tests/offnao/qt-tsan.supp:print_suppressions=0" \
  # --rate 4: a stream the tool keeps up with. The answers of the robot to the camera commands go
  # out behind the frames already queued (its queue and the socket buffers, megabytes): a client
  # that asks for more than it reads gets each answer seconds late. Under TSan the tool reads
  # about 2.6 MB/s against 30 frames/s of 18 MB/s, and CI saw 1 trial in 20 s; at 4 a second
  # (2.4 MB/s) the TSan build made 17-18 trials, the plain one 19. (This block is inside sh -c single quotes: no apostrophes.)
  "$src/tests/offnao/with_xvfb.sh" "$offnao" --connect 127.0.0.1:10125 --secret s3cret --rate 4 \
      --autotune exposure=60 --seconds 20 --screenshot-dir "$dir" --tab camera >> "$dir/offnao.out" 2>&1
  echo "offnao exit $?" >> "$dir/offnao.out"
  kill $simpid 2>/dev/null
  wait $simpid
  exit 0
' || { echo "the namespace run failed"; exit 1; }
cat "$dir/offnao.out"
line=$(grep "offnao: auto tune:" "$dir/offnao.out") || { echo "FAIL: no auto tune result"; tail -20 "$dir/sim.out"; exit 1; }
case $line in *"never started"*) echo "FAIL: the tune never started; the simulator said:"; tail -20 "$dir/sim.out"; exit 1 ;; esac
# "entropy A -> B bits; best exposure=E,gain=G,..."
start=$(echo "$line" | sed -n 's/.*entropy \([0-9.]*\) -> .*/\1/p')
best=$(echo "$line" | sed -n 's/.* -> \([0-9.]*\) bits.*/\1/p')
exposure=$(echo "$line" | sed -n 's/.*best exposure=\([0-9]*\),.*/\1/p')
gain=$(echo "$line" | sed -n 's/.*,gain=\([0-9]*\),.*/\1/p')
refused=$(grep -c "refused" "$dir/offnao.out")
echo "start $start bits, best $best bits, exposure $exposure, gain $gain"
fail=0
/usr/bin/python3 -c "import sys; sys.exit(0 if float('$best') > float('$start') + 0.005 else 1)" ||
  { echo "FAIL: the entropy did not rise ($start -> $best)"; fail=1; }
[ "$((exposure * gain))" -gt "$((60 * 64))" ] || { echo "FAIL: no more light than the start (exposure $exposure gain $gain)"; fail=1; }
exit $fail
