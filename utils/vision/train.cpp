// vision_train: the §4.8 colour calibration. Trains the weighted-kernel classifier from
// labelled samples (Samples.hpp) on recorded frames and compiles the constant-time table.
//   vision_train --frames DIR --samples FILE --table OUT.ctable [--kernel OUT.kernel]
//                [--kernel-in IN.kernel] [--radius 2.5] [--falloff 0.5] [--min-weight 0.5]
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>

#include "FrameSet.hpp"
#include "Samples.hpp"
#include "perception/vision/ColourKernel.hpp"
#include "ToolArgs.hpp"

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: vision_train --frames DIR --samples FILE --table OUT.ctable [--kernel OUT.kernel]\n"
               "                    [--kernel-in IN.kernel] [--radius CELLS] [--falloff F] [--min-weight W]\n");
  return 2;
}

float number(const std::string& opt, const std::string& v) {
  try {
    std::size_t used = 0;
    const float f = std::stof(v, &used);
    if (used != v.size()) throw std::invalid_argument(v);
    return f;
  } catch (const std::exception&) {
    throw std::runtime_error(opt + ": \"" + v + "\" is not a number");
  }
}

}  // namespace

int main(int argc, char** argv) {
  vision::tools::ToolArgs args;
  std::string why;
  if (!vision::tools::parseToolArgs(argc, argv,
                                    {"--frames", "--samples", "--table", "--kernel", "--kernel-in", "--radius",
                                     "--falloff", "--min-weight"},
                                    {}, args, why)) {
    std::fprintf(stderr, "vision_train: %s\n", why.c_str());
    return usage();
  }
  auto& a = args.values;
  if (!a.count("--frames") || !a.count("--samples") || !a.count("--table")) return usage();
  try {
    const float radius = a.count("--radius") ? number("--radius", a["--radius"]) : 2.5f;
    const float falloff = a.count("--falloff") ? number("--falloff", a["--falloff"]) : 0.5f;
    const float minWeight = a.count("--min-weight") ? number("--min-weight", a["--min-weight"]) : 0.5f;
    vision::ColourKernel kernel = a.count("--kernel-in") ? vision::ColourKernel::load(a["--kernel-in"])
                                                         : vision::ColourKernel(radius, falloff);
    const auto shapes = vision::tools::loadSamples(a["--samples"]);
    const auto frames = vision::tools::loadFrameSet(a["--frames"]);
    std::map<std::string, const vision::tools::RecordedFrame*> byName;
    for (const auto& f : frames) byName[f.name] = &f;
    std::map<int, long> perColour;
    for (const auto& s : shapes) {
      const auto it = byName.find(s.frame);
      if (it == byName.end())
        throw std::runtime_error(a["--samples"] + ":" + std::to_string(s.line) + ": no frame \"" + s.frame + "\"");
      const vision::YuvImage im = it->second->image();
      const int u0 = s.circle ? s.u0 - s.u1 : s.u0, u1 = s.circle ? s.u0 + s.u1 : s.u1;
      const int v0 = s.circle ? s.v0 - s.u1 : s.v0, v1 = s.circle ? s.v0 + s.u1 : s.v1;
      long n = 0;
      for (int v = std::max(0, v0); v <= std::min(im.height - 1, v1); ++v) {
        if (v % im.rowStep) continue;  // rows the frame does not store
        for (int u = std::max(0, u0); u <= std::min(im.width - 1, u1); ++u) {
          if (s.circle && (u - s.u0) * (u - s.u0) + (v - s.v0) * (v - s.v0) > s.u1 * s.u1) continue;
          kernel.addSample(im.y(u, v), im.u(u, v), im.v(u, v), s.colour);
          ++n;
        }
      }
      if (n == 0)
        throw std::runtime_error(a["--samples"] + ":" + std::to_string(s.line) + ": the shape covers no pixel of the frame");
      perColour[s.colour] += n;
    }
    const vision::ColourTable table = kernel.compile(minWeight);
    table.save(a["--table"]);
    if (a.count("--kernel")) kernel.save(a["--kernel"]);
    for (const auto& [c, n] : perColour)
      std::printf("%-8s %8ld samples\n", std::string(vision::colourNames[static_cast<std::size_t>(c)]).c_str(), n);
    long cells[vision::NUM_COLOURS] = {};
    for (int i = 0; i < vision::ColourTable::SIZE; ++i) ++cells[table.cells()[i]];
    for (int c = 0; c < vision::NUM_COLOURS; ++c)
      if (cells[c]) std::printf("table: %-12s %7ld cells\n", std::string(vision::colourNames[static_cast<std::size_t>(c)]).c_str(), cells[c]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vision_train: %s\n", e.what());
    return 1;
  }
  return 0;
}
