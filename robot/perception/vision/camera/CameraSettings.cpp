#include "perception/vision/camera/CameraSettings.hpp"

#include <linux/videodev2.h>

#include <sstream>
#include <stdexcept>

namespace vision {

std::vector<std::pair<std::uint32_t, std::int32_t>> CameraSettings::controls() const {
  std::vector<std::pair<std::uint32_t, std::int32_t>> c;
  // Automatic modes first: a manual exposure is ignored while auto exposure is on.
  c.emplace_back(V4L2_CID_EXPOSURE_AUTO, autoExposure ? V4L2_EXPOSURE_AUTO : V4L2_EXPOSURE_MANUAL);
  c.emplace_back(V4L2_CID_AUTO_WHITE_BALANCE, autoWhiteBalance);
  const std::pair<std::uint32_t, int> plain[] = {
      {V4L2_CID_EXPOSURE, exposure},     {V4L2_CID_GAIN, gain},       {V4L2_CID_BRIGHTNESS, brightness},
      {V4L2_CID_CONTRAST, contrast},     {V4L2_CID_SATURATION, saturation}, {V4L2_CID_HUE, hue},
      {V4L2_CID_RED_BALANCE, redBalance}, {V4L2_CID_BLUE_BALANCE, blueBalance}};
  for (const auto& [id, v] : plain)
    if (v >= 0) c.emplace_back(id, v);
  for (const auto& [off, v] : extra) c.emplace_back(V4L2_CID_BASE + off, v);
  return c;
}

std::vector<std::pair<std::uint32_t, std::int32_t>> parseCameraControls(const std::string& s) {
  std::vector<std::pair<std::uint32_t, std::int32_t>> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    if (b == std::string::npos) continue;
    item = item.substr(b, e - b + 1);
    const auto colon = item.find(':');
    try {
      if (colon == std::string::npos) throw std::invalid_argument("no ':'");
      std::size_t u1 = 0, u2 = 0;
      const long cid = std::stol(item.substr(0, colon), &u1);
      const long val = std::stol(item.substr(colon + 1), &u2);
      if (u1 != colon || u2 != item.size() - colon - 1 || cid < 0 || cid > 0xFFFF) throw std::invalid_argument("range");
      out.emplace_back(static_cast<std::uint32_t>(cid), static_cast<std::int32_t>(val));
    } catch (const std::exception&) {
      throw std::invalid_argument("vision.camera_controls: \"" + item +
                                  "\" is not cid:value (cid 0..65535 from V4L2_CID_BASE, integer value)");
    }
  }
  return out;
}

}  // namespace vision
