#include "Overlay.hpp"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>

namespace vision::tools {

namespace {
std::uint8_t clamp8(float x) { return static_cast<std::uint8_t>(std::clamp(x, 0.0f, 255.0f)); }
}  // namespace

cv::Mat toBgr(const YuvImage& im) {
  cv::Mat out(im.height, im.width, CV_8UC3);
  for (int v = 0; v < im.height; ++v) {
    auto* o = out.ptr<cv::Vec3b>(v);
    for (int u = 0; u < im.width; ++u) {
      // ITU-R BT.601 full-range conversion.
      const float y = im.y(u, v), cb = im.u(u, v) - 128.0f, cr = im.v(u, v) - 128.0f;
      o[u] = cv::Vec3b(clamp8(y + 1.772f * cb), clamp8(y - 0.344136f * cb - 0.714136f * cr),
                       clamp8(y + 1.402f * cr));
    }
  }
  return out;
}

cv::Scalar displayColour(Colour c) {
  switch (c) {
    case Green: return {0, 160, 0};
    case White: return {255, 255, 255};
    case Orange: return {0, 128, 255};
    case Yellow: return {0, 255, 255};
    case Blue: return {255, 64, 0};
    case Red: return {160, 0, 255};
    case Black: return {40, 40, 40};
    case Background: return {128, 0, 128};
    default: return {255, 230, 170};
  }
}

void writeContactSheets(const std::vector<cv::Mat>& tiles, int columns, int rows, const std::string& prefix) {
  if (tiles.empty()) return;
  const int w = tiles[0].cols, h = tiles[0].rows;
  const std::size_t perSheet = static_cast<std::size_t>(columns * rows), across = static_cast<std::size_t>(columns);
  for (std::size_t s = 0; s * perSheet < tiles.size(); ++s) {
    cv::Mat sheet(rows * h, columns * w, CV_8UC3, cv::Scalar(0, 0, 0));
    for (std::size_t k = 0; k < perSheet && s * perSheet + k < tiles.size(); ++k)
      tiles[s * perSheet + k].copyTo(
          sheet(cv::Rect(static_cast<int>(k % across) * w, static_cast<int>(k / across) * h, w, h)));
    cv::imwrite(prefix + std::to_string(s) + ".png", sheet);
  }
}

}  // namespace vision::tools
