// .pos keyframe scripts (§6.11): one pose per line, the 21 joint angles in degrees in the
// report's column order (HY HP LSP LSR LEY LER LHYP LHR LHP LKP LAP LAR RHR RHP RKP RAP RAR RSP
// RSR REY RER, which is body::Joints' order) followed by the time in ms to reach that pose.
// `#` starts a comment. An optional 23rd number is the stiffness for that keyframe (0..1,
// default 1): get-ups soften the joints that take the impact. An optional 24th is a hold in ms
// (default 0, issue 16): after its duration the keyframe's pose is kept until the measured
// angles arrive or stop moving, at most that long (ActionGenerator).
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "types/body.hpp"

struct Keyframe {
  std::array<float, body::Joints::NUM> angles{};  // rad
  float durationMs = 0;
  float stiffness = 1.0f;
  float holdMs = 0;  // 0: the next keyframe starts on time
};

class PosFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws PosFileError naming the file and line.
std::vector<Keyframe> loadPosFile(const std::string& path);
std::vector<Keyframe> parsePos(const std::string& text, const std::string& nameForErrors);
