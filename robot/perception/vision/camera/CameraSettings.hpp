// §4.8/§4.16 the Nao camera's controls: set by hand for a venue (exposure as low as blur
// allows while the colours still separate), so they are options, applied through V4L2 on the
// robot (NaoCamera) and by the simulator to its camera. -1 leaves a control at the driver's
// value. `extra` holds further raw controls as in the 2010 option vision.camera_controls:
// "cid:value,cid:value" with cid counted from V4L2_CID_BASE.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace vision {

struct CameraSettings {
  int autoExposure = 0;      // 0 off (manual exposure, §4.8), 1 on
  int autoWhiteBalance = 0;  // 0 off, 1 on
  int exposure = -1;
  int gain = -1;
  int brightness = -1;
  int contrast = -1;
  int saturation = -1;
  int hue = -1;
  int redBalance = -1;
  int blueBalance = -1;
  std::vector<std::pair<std::uint32_t, std::int32_t>> extra;  // (offset from V4L2_CID_BASE, value)

  // The (V4L2 control id, value) pairs to apply, in order, skipping the -1s.
  std::vector<std::pair<std::uint32_t, std::int32_t>> controls() const;
};

// Parses "cid:value,cid:value" (spaces allowed; empty: none). Throws std::invalid_argument
// naming the bad item.
std::vector<std::pair<std::uint32_t, std::int32_t>> parseCameraControls(const std::string& s);

}  // namespace vision
