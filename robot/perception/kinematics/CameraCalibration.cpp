#include "perception/kinematics/CameraCalibration.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "utils/options.hpp"

namespace kinematics {

namespace {
// The keys, in the file's [kinematics] section, of the four offsets.
struct OffsetKey {
  const char* key;  // without "kinematics."
  float CameraOffsetsDeg::*field;
};
constexpr OffsetKey kOffsetKeys[] = {{"cameraoffsetXtop", &CameraOffsetsDeg::xTop},
                                     {"cameraoffsetYtop", &CameraOffsetsDeg::yTop},
                                     {"cameraoffsetXbottom", &CameraOffsetsDeg::xBottom},
                                     {"cameraoffsetYbottom", &CameraOffsetsDeg::yBottom}};

std::string errnoText(const std::string& what, const std::string& path) {
  return what + " " + path + ": " + std::strerror(errno);
}
}  // namespace

std::string offsetsFileText(const CameraOffsetsDeg& o, const std::string& robot) {
  std::string s = "# Camera mount offsets (degrees, report §4.7) of " + robot +
                  ", saved by runswift from Off-Nao's Kinematic calibration tab\n"
                  "# (the stream's calibration command). runswift reads this file after its config files.\n"
                  "[kinematics]\n";
  char line[96];
  for (const OffsetKey& k : kOffsetKeys) {
    std::snprintf(line, sizeof line, "%s=%.4f\n", k.key, static_cast<double>(o.*(k.field)));
    s += line;
  }
  return s;
}

std::string writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return errnoText("cannot create", tmp);
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string e = errnoText("cannot write", tmp);
      ::close(fd);
      ::unlink(tmp.c_str());
      return e;
    }
    done += static_cast<std::size_t>(n);
  }
  // The data on the disk before the name points at it: a power cut then leaves the old file.
  if (::fsync(fd) != 0) {
    const std::string e = errnoText("cannot sync", tmp);
    ::close(fd);
    ::unlink(tmp.c_str());
    return e;
  }
  ::close(fd);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string e = errnoText("cannot rename " + tmp + " to", path);
    ::unlink(tmp.c_str());
    return e;
  }
  // And the rename itself (the directory's entry) on the disk.
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
  return "";
}

std::string CameraCalibration::set(const CameraOffsetsDeg& o, bool save) {
  if (save && !file_.empty()) {
    const std::string e = writeFileAtomically(file_, offsetsFileText(o, robot_));
    if (!e.empty()) return e;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  current_ = o;
  pending_ = o;
  hasPending_.store(true, std::memory_order_release);
  return "";
}

CameraOffsetsDeg CameraCalibration::current() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return current_;
}

bool CameraCalibration::take(KinematicsConfig& into) {
  if (!hasPending_.load(std::memory_order_acquire)) return false;
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || !pending_) return false;  // next cycle
  setOffsets(into, *pending_);
  pending_.reset();
  hasPending_.store(false, std::memory_order_relaxed);
  applied_.fetch_add(1, std::memory_order_relaxed);
  return true;
}

std::string applySavedOffsets(const options::Loaded& loaded, KinematicsConfig& config) {
  std::string path = config.offsetsFile;
  if (path == "none") return "";
  if (path.empty()) {
    if (loaded.configDir.empty() || loaded.robotName.empty()) return "";
    path = (std::filesystem::path(loaded.configDir) / (loaded.robotName + "-camera-offsets.cfg")).string();
  }
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return path;  // nothing saved yet
  CameraOffsetsDeg o = offsetsOf(config);
  for (const options::FileEntry& e : options::parseIniFile(path)) {
    const OffsetKey* k = nullptr;
    for (const OffsetKey& c : kOffsetKeys)
      if (e.key == std::string("kinematics.") + c.key) k = &c;
    const std::string where = path + ":" + std::to_string(e.line);
    if (!k) throw std::invalid_argument(where + ": '" + e.key + "' is not a camera offset (kinematics.cameraoffset*)");
    // The command line wins over a saved calibration (a test, a one-off run).
    const auto origin = loaded.origin.find(e.key);
    if (origin != loaded.origin.end() && origin->second == "command line") continue;
    char* end = nullptr;
    const float v = std::strtof(e.value.c_str(), &end);
    if (e.value.empty() || *end != '\0' || !std::isfinite(v) || std::fabs(v) > kMaxCameraOffsetDeg)
      throw std::invalid_argument(where + ": " + e.key + " = '" + e.value + "': must be an angle in degrees within +-45");
    o.*(k->field) = v;
  }
  setOffsets(config, o);
  return path;
}

}  // namespace kinematics
