#include "Samples.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include "utils/ReadFile.hpp"

namespace vision::tools {

std::vector<SampleShape> loadSamples(const std::string& path) {
  std::istringstream in = rsfile::openFile(path, rsfile::kTextDataMaxBytes, "samples");
  std::vector<SampleShape> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (const auto h = line.find('#'); h != std::string::npos) line.resize(h);
    std::istringstream ss(line);
    std::string frame, colour, shape;
    if (!(ss >> frame)) continue;
    auto fail = [&](const std::string& what) {
      throw std::runtime_error(path + ":" + std::to_string(n) + ": " + what);
    };
    if (!(ss >> colour >> shape)) fail("expected <frame> <colour> rect|circle ...");
    SampleShape s;
    s.frame = frame;
    s.line = n;
    const auto c = colourFromName(colour);
    if (!c || *c == Unclassified || *c == Background) fail("\"" + colour + "\" is not a trainable colour");
    s.colour = *c;
    if (shape == "rect") {
      if (!(ss >> s.u0 >> s.v0 >> s.u1 >> s.v1) || s.u1 < s.u0 || s.v1 < s.v0)
        fail("rect needs u0 v0 u1 v1 with u0 <= u1, v0 <= v1");
    } else if (shape == "circle") {
      s.circle = true;
      if (!(ss >> s.u0 >> s.v0 >> s.u1) || s.u1 <= 0) fail("circle needs cu cv radius > 0");
    } else {
      fail("unknown shape \"" + shape + "\" (rect or circle)");
    }
    std::string extra;
    if (ss >> extra) fail("unexpected \"" + extra + "\"");
    out.push_back(s);
  }
  return out;
}

}  // namespace vision::tools
