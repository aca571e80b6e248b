// One B-Human 2009 frame: an 8-bit grey PNG of 1280x240 holding the raw YUYV bytes of a
// 640x240 image, every second row of the camera's 640x480 frame (see the data's README.md).
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace bhuman {

struct YuyvFrame {
  cv::Mat raw;  // CV_8UC1, rows x (2 * width)
  int width = 0, height = 0;

  // Throws std::runtime_error naming the file if it cannot be read or has the wrong shape.
  static YuyvFrame load(const std::string& path);

  int y(int u, int v) const { return raw.ptr<unsigned char>(v)[2 * u]; }
  int cb(int u, int v) const { return raw.ptr<unsigned char>(v)[4 * (u / 2) + 1]; }
  int cr(int u, int v) const { return raw.ptr<unsigned char>(v)[4 * (u / 2) + 3]; }

  // The crude colour classes the overlay's pose fit needs (thresholds read off frames 0 and
  // 129: carpet Y 80-110 with V below 125; lines and walls Y above 140).
  bool green(int u, int v) const { return y(u, v) < 135 && cr(u, v) < 125; }
  bool white(int u, int v) const { return y(u, v) >= 145; }

  // BGR at the camera's full 640x480: every data row shown twice.
  cv::Mat toBgrFullHeight() const;
};

}  // namespace bhuman
