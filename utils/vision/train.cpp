// vision_train: the §4.8 colour calibration. Trains the weighted-kernel classifier from
// labelled samples (Samples.hpp) on recorded frames and compiles the constant-time table.
//   vision_train --frames DIR --samples FILE --table OUT.ctable [--kernel OUT.kernel]
//                [--kernel-in IN.kernel] [--radius 2.5] [--falloff 0.5] [--min-weight 0.5]
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>

#include "FrameSet.hpp"
#include "Samples.hpp"
#include "ToolOptions.hpp"
#include "perception/vision/ColourKernel.hpp"
#include "utils/options.hpp"

namespace po = boost::program_options;

int main(int argc, char** argv) {
  po::options_description desc("vision_train --frames DIR --samples FILE --table OUT.ctable [options]");
  vision::tools::addFrameOptions(desc, /*table=*/false);  // its --table is the one it writes
  desc.add_options()
      ("samples", po::value<std::string>()->required(), "labelled samples (Samples.hpp)")
      ("table", po::value<std::string>()->required(), "the colour table to write (.ctable)")
      ("kernel", po::value<std::string>(), "also write the trained kernel here")
      ("kernel-in", po::value<std::string>(), "start from this kernel instead of an empty one")
      ("radius", po::value<float>()->default_value(2.5f), "kernel radius (cells)")
      ("falloff", po::value<float>()->default_value(0.5f), "kernel weight falloff")
      ("min-weight", po::value<float>()->default_value(0.5f), "least weight a cell needs for a colour");
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("vision_train", argc, argv, desc, vm)) return *exit;
  std::map<std::string, std::string> a;  // the file names, by option
  for (const char* key : {"frames", "samples", "table", "kernel", "kernel-in"})
    if (vm.count(key)) a[std::string("--") + key] = vm[key].as<std::string>();
  try {
    const auto finite = [&](const char* key) {
      const float v = vm[key].as<float>();
      if (!std::isfinite(v)) throw std::runtime_error(std::string("--") + key + " must be a finite number");
      return v;
    };
    const float radius = finite("radius");
    const float falloff = finite("falloff");
    const float minWeight = finite("min-weight");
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
