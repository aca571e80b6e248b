#include "YuyvFrame.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include "utils/ReadFile.hpp"

namespace bhuman {

YuyvFrame YuyvFrame::load(const std::string& path) {
  YuyvFrame f;
  rsfile::checkFile(path, rsfile::kImageMaxBytes, "image");
  f.raw = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (f.raw.empty()) throw std::runtime_error("cannot read image " + path);
  if (f.raw.cols % 4 != 0 || !f.raw.isContinuous())
    throw std::runtime_error(path + ": " + std::to_string(f.raw.cols) +
                             " columns is not a YUYV row (a multiple of 4 bytes)");
  f.width = f.raw.cols / 2;
  f.height = f.raw.rows;
  return f;
}

cv::Mat YuyvFrame::toBgrFullHeight() const {
  const cv::Mat yuyv(height, width, CV_8UC2, const_cast<unsigned char*>(raw.data));
  cv::Mat bgr, full;
  cv::cvtColor(yuyv, bgr, cv::COLOR_YUV2BGR_YUYV);
  cv::resize(bgr, full, cv::Size(width, 2 * height), 0, 0, cv::INTER_NEAREST);
  return full;
}

}  // namespace bhuman
