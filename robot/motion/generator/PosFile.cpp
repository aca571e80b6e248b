#include "motion/generator/PosFile.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

#include "types/Coords.hpp"
#include "utils/LineTokenizer.hpp"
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
  text::LineTokenizer lines(text, name);  // '#' comments, blank lines skipped
  while (lines.next()) {
    std::vector<double> v;
    for (const std::string_view word : lines.words()) {
      const std::string tok(word);
      char* end = nullptr;
      const double x = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0' || !std::isfinite(x))
        throw PosFileError(lines.error("'" + tok + "' is not a number"));
      v.push_back(x);
    }
    const std::string where = lines.where();
    if (v.size() < body::Joints::NUM + 1 || v.size() > body::Joints::NUM + 3)
      throw PosFileError(where + ": expected 21 joint angles and a duration (and optionally a "
                         "stiffness and a hold), found " + std::to_string(v.size()) + " numbers");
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
    if (v.size() >= body::Joints::NUM + 2) {
      k.stiffness = static_cast<float>(v[body::Joints::NUM + 1]);
      if (k.stiffness < 0 || k.stiffness > 1)
        throw PosFileError(where + ": stiffness must be 0..1");
    }
    if (v.size() == body::Joints::NUM + 3) {
      k.holdMs = static_cast<float>(v[body::Joints::NUM + 2]);
      if (k.holdMs < 0 || k.holdMs > 5000) throw PosFileError(where + ": the hold must be 0..5000 ms");
    }
    frames.push_back(k);
  }
  if (frames.empty()) throw PosFileError(name + ": no keyframes");
  return frames;
}
