// vision_eval: runs the pipeline over a frame directory and compares the detections with hand
// labels, printing precision, recall and position error per object type.
//   vision_eval --frames DIR --table FILE.ctable --labels FILE.labels
#include <cstdio>
#include <map>
#include <memory>

#include "Evaluation.hpp"
#include "FrameSet.hpp"
#include "ToolArgs.hpp"
#include "perception/vision/Vision.hpp"

int main(int argc, char** argv) {
  const char* usage = "usage: vision_eval --frames DIR --table FILE.ctable --labels FILE.labels\n";
  vision::tools::ToolArgs args;
  std::string why;
  if (!vision::tools::parseToolArgs(argc, argv, {"--frames", "--table", "--labels"}, {}, args, why)) {
    std::fprintf(stderr, "vision_eval: %s\n%s", why.c_str(), usage);
    return 2;
  }
  auto& a = args.values;
  if (!a.count("--frames") || !a.count("--table") || !a.count("--labels")) {
    std::fputs(usage, stderr);
    return 2;
  }
  try {
    const auto labels = vision::tools::loadLabels(a["--labels"]);
    auto table = std::make_shared<const vision::ColourTable>(vision::ColourTable::load(a["--table"]));
    const auto frames = vision::tools::loadFrameSet(a["--frames"]);
    vision::Vision vis(table);
    std::map<std::string, vision::VisionFrame> dets;
    for (const auto& f : frames) {
      if (!f.geometry) throw std::runtime_error(f.path + ": no camera pose in the recording");
      vis.process(f.image(), *f.geometry, dets[f.name]);
    }
    std::printf("%zu frames, %zu labelled\n%s", frames.size(), labels.size(),
                vision::tools::evaluate(labels, dets).report().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vision_eval: %s\n", e.what());
    return 1;
  }
  return 0;
}
