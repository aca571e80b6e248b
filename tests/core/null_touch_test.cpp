// NullTouch is clocked at the DCM's 100 Hz by sleeping, not spinning.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include "motion/touch/NullTouch.hpp"

namespace {
rstime::Microseconds cpuTimeUs() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1'000'000LL + u.ru_utime.tv_usec + u.ru_stime.tv_usec;
}
}  // namespace

TEST(NullTouch, TicksAt100HzWithoutSpinning) {
  NullTouch touch;
  const rstime::Microseconds cpu0 = cpuTimeUs();
  const rstime::Microseconds t0 = rstime::nowUs();
  int frames = 0;
  std::uint64_t lastSeq = touch.read().sequence;
  std::uint64_t seqAdvance = 0;
  while (rstime::nowUs() - t0 < 1'000'000) {
    const TouchFrame f = touch.read();
    seqAdvance += f.sequence - lastSeq;
    lastSeq = f.sequence;
    ++frames;
  }
  const rstime::Microseconds cpu = cpuTimeUs() - cpu0;
  // 100 Hz +-10% over one second (a loose bound on a shared machine).
  EXPECT_GE(frames, 90);
  EXPECT_LE(frames, 110);
  EXPECT_GE(seqAdvance, static_cast<std::uint64_t>(frames));  // sequence counts DCM cycles
  // A spinning loop would burn ~1 s of CPU; sleeping costs a few ms.
  EXPECT_LT(cpu, 200'000) << "NullTouch is busy-waiting";
}

TEST(NullTouch, LooksLikeARobotAtRest) {
  NullTouch touch;
  const TouchFrame f = touch.read();
  EXPECT_NEAR(f.sensors.sensors[body::Sensors::InertialAccZ], -9.81f, 0.01f);
  EXPECT_NEAR(f.sensors.totalFootWeight(), 4.84f, 0.01f);
  EXPECT_GT(f.timestamp, 0);
}

TEST(NullTouch, ALateReaderSeesMissedFrames) {
  NullTouch touch;
  touch.read();
  rstime::sleepForUs(55'000);
  const TouchFrame f = touch.read();
  EXPECT_GE(f.missedFrames, 3u);
}
