// vision_eval: runs the pipeline over a frame directory and compares the detections with hand
// labels, printing precision, recall and position error per object type: over all labelled
// frames, then the tuned frames and the held-out block (the labels file's `held-out` line)
// separately.
//   vision_eval --frames DIR --table FILE.ctable --labels FILE.labels
#include <boost/program_options.hpp>
#include <cstdio>
#include <map>
#include <memory>

#include "Evaluation.hpp"
#include "FrameSet.hpp"
#include "ToolOptions.hpp"
#include "perception/vision/Vision.hpp"
#include "utils/options.hpp"

namespace po = boost::program_options;

int main(int argc, char** argv) {
  po::options_description desc("vision_eval --frames DIR --table FILE.ctable --labels FILE.labels");
  vision::tools::addFrameOptions(desc);
  vision::tools::addBallRadiusOption(desc);
  desc.add_options()("labels", po::value<std::string>()->required(), "hand labels (.labels)")(
      "robots", po::bool_switch(), "also print each frame's robot detections and labels");
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("vision_eval", argc, argv, desc, vm)) return *exit;
  const auto arg = [&](const char* key) { return vm[key].as<std::string>(); };
  try {
    const auto labels = vision::tools::loadLabels(arg("labels"));
    auto table = std::make_shared<const vision::ColourTable>(vision::ColourTable::load(arg("table")));
    const auto frames = vision::tools::loadFrameSet(arg("frames"));
    vision::Vision vis(table, vision::tools::paramsFrom(vm));
    std::map<std::string, vision::VisionFrame> dets;
    for (const auto& f : frames) {
      if (!f.geometry) throw std::runtime_error(f.path + ": no camera pose in the recording");
      vis.process(f.image(), *f.geometry, dets[f.name]);
    }
    if (vm["robots"].as<bool>())
      for (const auto& [name, d] : dets) {
        const auto it = labels.find(name);
        std::printf("%s robots:", name.c_str());
        for (int i = 0; i < d.numRobots; ++i) {
          const auto& r = d.robots[static_cast<std::size_t>(i)];
          std::printf(" [%s %d %d %d %d]", vision::colourNames[r.team].data(), r.box.left, r.box.top, r.box.right,
                      r.box.bottom);
        }
        if (it != labels.end())
          for (const auto& r : it->second.robots) std::printf(" label(%.0f %.0f %.0f %.0f)", r.u0, r.v0, r.u1, r.v1);
        std::printf("\n");
      }
    std::printf("%zu frames, %zu labelled\n%s", frames.size(), labels.size(),
                vision::tools::evaluate(labels, dets).report().c_str());
    const auto held = vision::tools::selectBlock(labels, true);
    if (!held.empty()) {
      const auto tuned = vision::tools::selectBlock(labels, false);
      std::printf("\n== tuned block: %zu labelled frames ==\n%s", tuned.size(),
                  vision::tools::evaluate(tuned, dets).report().c_str());
      std::printf("\n== held-out block: %zu labelled frames (%s..%s) ==\n%s", held.size(), held.begin()->first.c_str(),
                  held.rbegin()->first.c_str(), vision::tools::evaluate(held, dets).report().c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vision_eval: %s\n", e.what());
    return 1;
  }
  return 0;
}
