// The Perception thread's module (§3.1.2): once per camera frame, the fixed sequence of stages
// (perception/PerceptionStages.hpp: kinematics -> vision -> localisation -> behaviour, and the
// taps), each of which names the sections it reads and writes.
//  - With a camera, read() blocks until the next frame, so the camera clocks the thread (30 Hz
//    per camera). Without one (offline, vision.camera=none) the watcher's 30 Hz period does,
//    on the injected clock (utils/Clock.hpp): 30 cycles a second of simulated time in the
//    simulator, however fast that runs.
//  - Each cycle: the frame, then Motion's section (its newest joint angles, foot sensors,
//    odometry), then the stages in order; last, the camera behaviour chose for the next frame.
// Reads: the motion section (here) and, in the stages, team, game and buttons. Writes (in the
// stages): perception, localisation, own and behaviour.
#pragma once

#include <memory>
#include <vector>

#include "blackboard/Section.hpp"
#include "perception/PerceptionStage.hpp"
#include "perception/vision/camera/Camera.hpp"
#include "thread/Module.hpp"
#include "types/MotionBlackboard.hpp"

class PerceptionAdapter : public Module {
 public:
  // `camera` may be null (no camera); it outlives rebuilt modules.
  PerceptionAdapter(const Section<MotionBlackboard>& motion, std::shared_ptr<vision::Camera> camera,
                    std::vector<std::unique_ptr<PerceptionStage>> stages);
  void tick() override;

 private:
  const Section<MotionBlackboard>& motionIn_;
  std::shared_ptr<vision::Camera> camera_;
  std::vector<std::unique_ptr<PerceptionStage>> stages_;
  PerceptionCycle cycle_{};
  std::uint64_t lastMotionTicks_ = 0;
};
