#include "perception/vision/VisionConfig.hpp"

#include <boost/program_options.hpp>
#include <stdexcept>

namespace po = boost::program_options;

namespace vision {

namespace {

struct IntKey {
  const char* key;
  int CameraSettings::*field;
  int min, max;
  const char* help;
};

const IntKey INT_KEYS[] = {
    {"vision.auto_exposure", &CameraSettings::autoExposure, 0, 1, "1: the camera's automatic exposure (§4.8 sets it by hand: 0)"},
    {"vision.auto_white_balance", &CameraSettings::autoWhiteBalance, 0, 1, "1: automatic white balance"},
    {"vision.exposure", &CameraSettings::exposure, -1, 65535, "exposure: as low as blur allows (§4.8); -1 driver default"},
    {"vision.gain", &CameraSettings::gain, -1, 65535, "gain; -1 driver default"},
    {"vision.brightness", &CameraSettings::brightness, -1, 65535, "brightness; -1 driver default"},
    {"vision.contrast", &CameraSettings::contrast, -1, 65535, "contrast; -1 driver default"},
    {"vision.saturation", &CameraSettings::saturation, -1, 65535, "saturation; -1 driver default"},
    {"vision.hue", &CameraSettings::hue, -1, 65535, "hue; -1 driver default"},
    {"vision.red_balance", &CameraSettings::redBalance, -1, 65535, "red balance; -1 driver default"},
    {"vision.blue_balance", &CameraSettings::blueBalance, -1, 65535, "blue balance; -1 driver default"},
};

}  // namespace

void addVisionOptions(po::options_description& desc) {
  const VisionConfig d;
  desc.add_options()
      ("vision.camera", po::value<std::string>()->default_value(d.camera), "camera seam: nao (V4L2), sim (the simulator's rendered frames), perfect (the simulator's ground-truth detections, no pixels), replay or none (no frames)")
      ("vision.top_device", po::value<std::string>()->default_value(d.topDevice), "V4L2 device of the top camera")
      ("vision.bottom_device", po::value<std::string>()->default_value(d.bottomDevice), "V4L2 device of the bottom camera")
      ("vision.colour_table", po::value<std::string>()->default_value(d.colourTable), "colour table file (.ctable, §4.8)")
      ("vision.camera_controls", po::value<std::string>()->default_value(""),
       "more V4L2 controls, \"cid:value,...\" with cid counted from V4L2_CID_BASE");
  desc.add_options()
      ("vision.sim_shm_name", po::value<std::string>()->default_value(d.simShmName),
       "camera=sim or perfect: the simulator's camera block of this robot (shared memory)")
      ("vision.sim_timeout_ms", po::value<int>()->default_value(d.simTimeoutMs),
       "camera=sim: no block or no new frame for this long is a camera error (ms)");
  const CameraSettings s;
  for (const auto& k : INT_KEYS) desc.add_options()(k.key, po::value<int>()->default_value(s.*k.field), k.help);
}

VisionConfig visionConfig(const po::variables_map& vm) {
  VisionConfig c;
  c.camera = vm["vision.camera"].as<std::string>();
  if (c.camera != "nao" && c.camera != "sim" && c.camera != "perfect" && c.camera != "replay" && c.camera != "none")
    throw std::invalid_argument("vision.camera: \"" + c.camera + "\" is not nao, sim, perfect, replay or none");
  c.topDevice = vm["vision.top_device"].as<std::string>();
  c.bottomDevice = vm["vision.bottom_device"].as<std::string>();
  c.colourTable = vm["vision.colour_table"].as<std::string>();
  if (c.colourTable.empty()) throw std::invalid_argument("vision.colour_table: empty path");
  for (const auto& k : INT_KEYS) {
    const int v = vm[k.key].as<int>();
    if (v < k.min || v > k.max)
      throw std::invalid_argument(std::string(k.key) + ": " + std::to_string(v) + " is outside " +
                                  std::to_string(k.min) + ".." + std::to_string(k.max));
    c.settings.*k.field = v;
  }
  c.settings.extra = parseCameraControls(vm["vision.camera_controls"].as<std::string>());
  c.simShmName = vm["vision.sim_shm_name"].as<std::string>();
  if (c.simShmName.size() < 2 || c.simShmName[0] != '/' || c.simShmName.find('/', 1) != std::string::npos)
    throw std::invalid_argument("vision.sim_shm_name: \"" + c.simShmName + "\" is not a shared-memory name (/name)");
  c.simTimeoutMs = vm["vision.sim_timeout_ms"].as<int>();
  if (c.simTimeoutMs <= 0)
    throw std::invalid_argument("vision.sim_timeout_ms: " + std::to_string(c.simTimeoutMs) + " must be positive");
  return c;
}

}  // namespace vision
