#include "motion/generator/PosFile.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "types/Coords.hpp"
#include "utils/ReadFile.hpp"

std::vector<Keyframe> loadPosFile(const std::string& path) {
  try {
    return parsePos(rsfile::readFile(path, rsfile::kTextDataMaxBytes, ""), path);
  } catch (const rsfile::FileError& e) {
    throw PosFileError(e.what());
  }
}

std::vector<Keyframe> parsePos(const std::string& text, const std::string& name) {
  std::vector<Keyframe> frames;
  std::istringstream lines(text);
  std::string line;
  int lineNo = 0;
  while (std::getline(lines, line)) {
    ++lineNo;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    std::vector<double> v;
    std::string tok;
    while (fields >> tok) {
      char* end = nullptr;
      const double x = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0' || !std::isfinite(x))
        throw PosFileError(name + ":" + std::to_string(lineNo) + ": '" + tok + "' is not a number");
      v.push_back(x);
    }
    if (v.empty()) continue;
    const std::string where = name + ":" + std::to_string(lineNo);
    if (v.size() != body::Joints::NUM + 1 && v.size() != body::Joints::NUM + 2)
      throw PosFileError(where + ": expected 21 joint angles and a duration (and optionally a "
                         "stiffness), found " + std::to_string(v.size()) + " numbers");
    Keyframe k;
    for (std::size_t j = 0; j < body::Joints::NUM; ++j) {
      k.angles[j] = units::deg2rad(static_cast<float>(v[j]));
      const auto& lim = body::Joints::limits[j];
      // Allow half a degree of slack: 2010 files write 0 for rolls whose V3.2 limit is 0.5 deg.
      if (k.angles[j] < lim.min - 0.01f || k.angles[j] > lim.max + 0.01f)
        throw PosFileError(where + ": " + std::string(body::Joints::names[j]) + " = " +
                           std::to_string(v[j]) + " deg is outside its range");
    }
    k.durationMs = static_cast<float>(v[body::Joints::NUM]);
    if (k.durationMs <= 0) throw PosFileError(where + ": the duration must be positive (ms)");
    if (v.size() == body::Joints::NUM + 2) {
      k.stiffness = static_cast<float>(v[body::Joints::NUM + 1]);
      if (k.stiffness < 0 || k.stiffness > 1)
        throw PosFileError(where + ": stiffness must be 0..1");
    }
    frames.push_back(k);
  }
  if (frames.empty()) throw PosFileError(name + ": no keyframes");
  return frames;
}
