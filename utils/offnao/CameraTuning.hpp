// The Camera tab's Auto Tune (§4.16): image entropy (eq. 4.1, on the Y, U and V channels as the
// 2010 implementation did) and a hill climb over the camera's controls that keeps a step when it
// raises the entropy. Plain classes: the climb is driven by whoever measures (the tab: set the
// controls on the robot, wait for a frame, measure), so it is tested with any function.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace offnao::tool {

// -sum p log2 p over each of the Y, U and V histograms of a YUYV image (bits, 0..24).
double imageEntropy(const std::uint8_t* yuyv, int width, int height);

struct CameraControl {
  std::string name;  // the "camera" command's control name ("exposure", "gain", "redbalance", ...)
  int min = 0, max = 255, step = 8;
  int value = 0;
};

// The V4L2 controls of CameraSettings.hpp with the Nao V3 camera's ranges.
std::vector<CameraControl> defaultCameraControls();

class HillClimb {
 public:
  // Starts from the controls' values; each round tries each control one step up and down and
  // keeps the best; when a round improves nothing the step halves, down to 1; then done().
  explicit HillClimb(std::vector<CameraControl> controls, int maxTrials = 200);
  // The settings to measure next (the current best with one control moved).
  const std::vector<CameraControl>& candidate() const { return candidate_; }
  // The entropy measured with candidate(). The first call measures the start.
  void report(double entropy);
  bool done() const { return done_; }
  const std::vector<CameraControl>& best() const { return best_; }
  double bestEntropy() const { return bestEntropy_; }
  int trials() const { return trials_; }

 private:
  void propose();
  std::vector<CameraControl> best_, candidate_;
  std::vector<int> steps_;
  double bestEntropy_ = -1;
  bool started_ = false, done_ = false, improvedThisRound_ = false;
  std::size_t control_ = 0;
  int direction_ = +1;
  int trials_ = 0, maxTrials_;
};

}  // namespace offnao::tool
