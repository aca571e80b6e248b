// The camera mount offsets (§4.7) changed while runswift runs (issue 18: Off-Nao's Kinematic
// calibration tab sends them with the stream's "calibration" command). The Off-Nao transmitter's
// thread hands new offsets in; Perception's Kinematics stage takes them at the start of its next
// cycle, without waiting (a try-lock: a cycle that meets the lock taken takes them a cycle later).
//
// Persisting: the offsets are written to `file` (kinematics.offsetsfile; by default
// <config-dir>/<robot>-camera-offsets.cfg) in runswift's INI form, as a new file beside it that is
// fsync'ed and then renamed over the old one, so a power cut leaves the old file or the new one,
// never half of one. At start-up runswift reads that file after its config files
// (applySavedOffsets): what a calibration saved wins over <robot>.cfg, the command line over both.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "perception/kinematics/KinematicsConfig.hpp"

namespace options {
struct Loaded;
}

namespace kinematics {

// The four offsets in degrees, as the kinematics.cameraoffset* keys.
struct CameraOffsetsDeg {
  float xTop = 0, yTop = 0, xBottom = 0, yBottom = 0;
  friend bool operator==(const CameraOffsetsDeg&, const CameraOffsetsDeg&) = default;
};
inline CameraOffsetsDeg offsetsOf(const KinematicsConfig& c) {
  return {c.cameraOffsetXTop, c.cameraOffsetYTop, c.cameraOffsetXBottom, c.cameraOffsetYBottom};
}
inline void setOffsets(KinematicsConfig& c, const CameraOffsetsDeg& o) {
  c.cameraOffsetXTop = o.xTop;
  c.cameraOffsetYTop = o.yTop;
  c.cameraOffsetXBottom = o.xBottom;
  c.cameraOffsetYBottom = o.yBottom;
}
inline constexpr float kMaxCameraOffsetDeg = 45;  // as kinematicsConfig's check

// The INI text of a saved calibration (the keys runswift reads back).
std::string offsetsFileText(const CameraOffsetsDeg& o, const std::string& robot);
// Writes `text` to `path` through `path`.tmp-<pid>, fsync and rename. "" on success, else what
// failed, naming the file.
std::string writeFileAtomically(const std::string& path, const std::string& text);

class CameraCalibration {
 public:
  // `file`: where set() saves ("" never saves).
  CameraCalibration(const CameraOffsetsDeg& initial, std::string file, std::string robot)
      : file_(std::move(file)), robot_(std::move(robot)), current_(initial) {}

  // Off-Nao transmitter thread. Saves first (if `save` and there is a file), then hands the
  // offsets to Perception. "" on success; else why it could not save (nothing handed over).
  std::string set(const CameraOffsetsDeg& o, bool save);
  CameraOffsetsDeg current() const;
  const std::string& file() const { return file_; }

  // Perception thread: true and `into`'s offsets set when new ones came since the last call.
  bool take(KinematicsConfig& into);
  bool pending() const { return hasPending_.load(std::memory_order_acquire); }
  std::uint64_t applied() const { return applied_.load(std::memory_order_relaxed); }

 private:
  const std::string file_, robot_;
  mutable std::mutex mutex_;
  CameraOffsetsDeg current_;
  std::optional<CameraOffsetsDeg> pending_;
  std::atomic<bool> hasPending_{false};
  std::atomic<std::uint64_t> applied_{0};
};

// Start-up: the file kinematics.offsetsfile names (default <configDir>/<robot>-camera-offsets.cfg)
// into `config`'s offsets where the command line did not set them. Returns the file's path ("" if
// saving is off). Throws std::invalid_argument naming the file and line on a bad file.
std::string applySavedOffsets(const options::Loaded& loaded, KinematicsConfig& config);

}  // namespace kinematics
