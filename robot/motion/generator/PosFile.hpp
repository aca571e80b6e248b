// .pos keyframe scripts (§6.11): one pose per line, the 21 joint angles in degrees in the
// report's column order (HY HP LSP LSR LEY LER LHYP LHR LHP LKP LAP LAR RHR RHP RKP RAP RAR RSP
// RSR REY RER, which is body::Joints' order) followed by the time in ms to reach that pose.
// `#` starts a comment. An optional 23rd number is the stiffness for that keyframe (0..1,
// default 1): get-ups soften the joints that take the impact.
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
};

class PosFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws PosFileError naming the file and line.
std::vector<Keyframe> loadPosFile(const std::string& path);
std::vector<Keyframe> parsePos(const std::string& text, const std::string& nameForErrors);
