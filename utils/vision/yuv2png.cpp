// vision_yuv2png --frames DIR --out OUTDIR [--grid]: the recorded frames as RGB PNGs at camera resolution (for looking
// at them and for labelling; coordinates in the PNGs are the pipeline's camera coordinates).
#include <boost/program_options.hpp>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include <opencv2/imgproc.hpp>
#include <vector>

#include "FrameSet.hpp"
#include "Overlay.hpp"
#include "ToolOptions.hpp"
#include "utils/options.hpp"

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  po::options_description desc("vision_yuv2png --frames DIR --out OUTDIR [--grid]");
  vision::tools::addFrameOptions(desc, /*table=*/false);
  desc.add_options()
      ("out", po::value<std::string>()->required(), "folder for the PNGs and contact sheets")
      ("grid", "draw a 40 px grid with its coordinates");
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("vision_yuv2png", argc, argv, desc, vm)) return *exit;
  const bool grid = vm.count("grid") > 0;
  const std::string outDir = vm["out"].as<std::string>();
  try {
    std::filesystem::create_directories(outDir);
    const auto frames = vision::tools::loadFrameSet(vm["frames"].as<std::string>());
    std::vector<cv::Mat> thumbs;
    for (const auto& f : frames) {
      cv::Mat bgr = vision::tools::toBgr(f.image());
      if (grid) {  // a 40 px grid with its coordinates, for reading positions off by eye
        for (int u = 0; u < bgr.cols; u += 40) {
          cv::line(bgr, {u, 0}, {u, bgr.rows - 1}, {0, 0, 0}, 1);
          cv::putText(bgr, std::to_string(u), {u + 1, 10}, cv::FONT_HERSHEY_PLAIN, 0.7, {0, 255, 255}, 1);
        }
        for (int v = 0; v < bgr.rows; v += 40) {
          cv::line(bgr, {0, v}, {bgr.cols - 1, v}, {0, 0, 0}, 1);
          cv::putText(bgr, std::to_string(v), {1, v + 10}, cv::FONT_HERSHEY_PLAIN, 0.7, {0, 255, 255}, 1);
        }
      }
      cv::imwrite(outDir + "/" + f.name + ".png", bgr);
      cv::Mat t;
      cv::resize(bgr, t, cv::Size(256, 192), 0, 0, cv::INTER_AREA);
      cv::putText(t, f.name, {4, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.7, {0, 255, 255}, 2);
      thumbs.push_back(t);
    }
    // Contact sheets of 8x4 thumbnails, for a first look at a whole recording.
    vision::tools::writeContactSheets(thumbs, 8, 4, outDir + "/sheet");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vision_yuv2png: %s\n", e.what());
    return 1;
  }
  return 0;
}
