// vision_yuv2png DIR OUTDIR: the recorded frames as RGB PNGs at camera resolution (for looking
// at them and for labelling; coordinates in the PNGs are the pipeline's camera coordinates).
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include <opencv2/imgproc.hpp>
#include <vector>

#include "FrameSet.hpp"
#include "Overlay.hpp"

int main(int argc, char** argv) {
  const bool grid = argc == 4 && std::string(argv[3]) == "--grid";
  if (argc != 3 && !grid) {
    std::fprintf(stderr, "usage: vision_yuv2png FRAME_DIR OUT_DIR [--grid]\n");
    return 2;
  }
  try {
    std::filesystem::create_directories(argv[2]);
    const auto frames = vision::tools::loadFrameSet(argv[1]);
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
      cv::imwrite(std::string(argv[2]) + "/" + f.name + ".png", bgr);
      cv::Mat t;
      cv::resize(bgr, t, cv::Size(256, 192), 0, 0, cv::INTER_AREA);
      cv::putText(t, f.name, {4, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.7, {0, 255, 255}, 2);
      thumbs.push_back(t);
    }
    // Contact sheets of 8x4 thumbnails, for a first look at a whole recording.
    for (std::size_t s = 0; s * 32 < thumbs.size(); ++s) {
      cv::Mat sheet(4 * 192, 8 * 256, CV_8UC3, cv::Scalar(0, 0, 0));
      for (std::size_t k = 0; k < 32 && s * 32 + k < thumbs.size(); ++k)
        thumbs[s * 32 + k].copyTo(sheet(cv::Rect(static_cast<int>(k % 8) * 256, static_cast<int>(k / 8) * 192, 256, 192)));
      cv::imwrite(std::string(argv[2]) + "/sheet" + std::to_string(s) + ".png", sheet);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vision_yuv2png: %s\n", e.what());
    return 1;
  }
  return 0;
}
