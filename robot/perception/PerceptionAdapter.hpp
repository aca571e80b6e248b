// The Perception thread's module (§3.1.2): camera -> kinematics -> vision -> localisation ->
// behaviour, once per camera frame.
//  - With a camera, read() blocks until the next frame, so the camera clocks the thread (30 Hz
//    per camera). Without one (offline, vision.camera=none) the watcher's 30 Hz period does,
//    on the injected clock (utils/Clock.hpp): 30 cycles a second of simulated time in the
//    simulator, however fast that runs.
//  - Kinematics runs every cycle from Motion's newest joint angles and foot sensors (§4.3).
//  - Vision runs on each frame with that frame's camera geometry (§4.8-4.15); a camera that
//    delivers detections instead of pixels (the simulator's perfect perception) replaces it.
//  - Localisation (chapter 5) runs every cycle: Motion's odometry, action and feet, the new
//    frame's detections (if any) and the team's balls in; the localisation section out.
//  - Behaviour (§3.3, chapter 7) runs last: the embedded Python skill reads a snapshot of this
//    cycle's sections and returns the ActionCommand Motion executes and the camera streamed
//    next; without Python (behaviour.skill=none, no behaviour folder) the configured default
//    ActionCommand (default.* options: "what Motion does while behaviour is not running", §3.5).
//  - Taps (recording/PerceptionTap.hpp: the recorder, the Off-Nao stream) get the cycle's frame
//    and sections last; they copy or drop, never block (issue 18).
// Reads: motion, team, game, buttons. Writes: perception (geometry, detections), localisation
// (pose, balls, obstacles), own (what the team transmitter sends) and behaviour.
#pragma once

#include <memory>

#include "blackboard/Blackboard.hpp"
#include "perception/behaviour/BehaviourStage.hpp"
#include "perception/kinematics/Kinematics.hpp"
#include "perception/localisation/LocalisationLog.hpp"
#include "perception/localisation/Localiser.hpp"
#include "perception/vision/Vision.hpp"
#include "perception/vision/camera/Camera.hpp"
#include "recording/PerceptionTap.hpp"
#include "thread/Module.hpp"
#include "types/ActionCommand.hpp"
#include "utils/Clock.hpp"

class PerceptionAdapter : public Module {
 public:
  // `camera` and `vision` may be null (no camera); `camera` outlives rebuilt modules.
  // `clock`: the injected clock (utils/Clock.hpp) the team's ages and the ball's "seen at" are
  // on; it outlives rebuilt modules.
  PerceptionAdapter(Blackboard& bb, const rstime::Clock& clock, const ActionCommand::Body& defaultBody,
                    const kinematics::KinematicsConfig& kinematicsConfig,
                    std::shared_ptr<vision::Camera> camera,
                    std::shared_ptr<const vision::ColourTable> colourTable,
                    const loc::LocalisationConfig& localisationConfig = {},
                    const behaviour::StageSettings& behaviourSettings = {},
                    std::shared_ptr<recording::PerceptionTap> tap = nullptr);
  void tick() override;

 private:
  Blackboard& bb_;
  const rstime::Clock& clock_;
  ActionCommand::Body defaultBody_;
  kinematics::Kinematics kinematics_;
  std::shared_ptr<vision::Camera> camera_;
  std::unique_ptr<vision::Vision> vision_;
  loc::Localiser localiser_;
  loc::LocalisationState localisation_{};
  std::unique_ptr<loc::LocalisationLog> localisationLog_;  // localisation.logfile, if set
  PerceptionBlackboard perception_{};
  OwnState own_{};
  BehaviourBlackboard out_{};
  behaviour::BehaviourStage behaviour_;
  std::uint64_t lastMotionTicks_ = 0;
  std::shared_ptr<recording::PerceptionTap> tap_;  // may be null
};
