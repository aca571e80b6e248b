// The project's one small random-number generator (issue 12): Marsaglia's xorshift32, for the
// places that need many cheap, repeatable draws and no statistics beyond "spread out": the
// vision RANSACs (field edge, §4.10; ball circle fits, §4.14.1: the same frame always gives the
// same answer, so a replay reproduces Perception's outputs), the simulator's per-byte camera
// noise, and tests that generate inputs. Anything that needs a distribution uses <random>.
// Header-only and inline, in robot/utils, so vision and the tools include it at no cost.
#pragma once

#include <cstdint>

namespace rsrandom {

struct XorShift32 {
  std::uint32_t s;  // the state; must not be 0 (it would stay 0)

  std::uint32_t next() {
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    return s;
  }
  // Uniform in 0..n-1 by a multiply and a shift: `next() % n` is an integer division, tens of
  // cycles, and a RANSAC draws hundreds a frame.
  int below(int n) { return static_cast<int>(static_cast<std::uint64_t>(next()) * static_cast<std::uint32_t>(n) >> 32); }
};

}  // namespace rsrandom
