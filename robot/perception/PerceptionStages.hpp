// The Perception thread's stages (PerceptionStage.hpp), in the order they run:
//
//   Kinematics        cycle.motion -> cycle.perception.geometry (§4.3)
//   Vision            cycle.frame, geometry -> cycle.perception.vision/.frames, cycle.newFrame
//                     (§4.8-4.15; perfect perception's detections in place of pixels)
//   PublishPerception cycle.perception (+1 cycle) -> the perception section
//   TeamAndGame       the team and game sections (a replay's: the recorded ones) -> cycle.team,
//                     cycle.game, cycle.nowUs
//   Localisation      motion, new frame, team balls, game's goal colour -> cycle.localisation and
//                     the localisation section (chapter 5)
//   TeamReport        localisation, the new frame's ball -> the own section (§3.4.2)
//   Behaviour         the cycle and the buttons section -> cycle.request (as the taps' steer()
//                     leaves it: the Off-Nao remote control), cycle.selectCamera and the
//                     behaviour section (§3.3, chapter 7)
//   Taps              the whole cycle -> the recorder, the Off-Nao stream (issue 18)
//
// Each constructor takes the sections the stage reads (const) and the one it writes; nothing
// else of the blackboard.
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "blackboard/Section.hpp"
#include "perception/PerceptionStage.hpp"
#include "perception/behaviour/BehaviourStage.hpp"
#include "perception/kinematics/CameraCalibration.hpp"
#include "perception/kinematics/Kinematics.hpp"
#include "perception/kinematics/TorsoTiltFilter.hpp"
#include "perception/localisation/LocalisationConfig.hpp"
#include "perception/localisation/LocalisationLog.hpp"
#include "perception/localisation/Localiser.hpp"
#include "perception/vision/ColourTable.hpp"
#include "perception/vision/Vision.hpp"
#include "recording/PerceptionTap.hpp"
#include "transmitter/OwnState.hpp"
#include "types/BehaviourBlackboard.hpp"
#include "utils/Clock.hpp"

struct Blackboard;

namespace stage {

// `calibration` (may be null): camera offsets sent while running (Off-Nao's calibration command),
// taken at the start of a cycle. config.logFile non-empty: writes there each frame's camera pose
// from the legs, the IMU and both fused (throws std::runtime_error naming the file if it cannot).
class Kinematics final : public PerceptionStage {
 public:
  explicit Kinematics(const kinematics::KinematicsConfig& config,
                      std::shared_ptr<kinematics::CameraCalibration> calibration = nullptr);
  void run(PerceptionCycle& c) override;
  const char* name() const override { return "kinematics"; }

 private:
  void log(const PerceptionCycle& c, const kinematics::LegChain& chain, const std::array<float, 2>& imu,
           const std::array<float, 2>& fused);

  kinematics::Kinematics kinematics_;
  std::shared_ptr<kinematics::CameraCalibration> calibration_;
  kinematics::TorsoTiltFilter tiltFilter_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> log_{nullptr, &std::fclose};
};

// `colourTable` null: no pixel vision (perfect perception, or no table); detections a camera
// delivers are still taken.
class Vision final : public PerceptionStage {
 public:
  Vision(std::shared_ptr<const vision::ColourTable> colourTable, const vision::VisionParams& params);
  void run(PerceptionCycle& c) override;
  const char* name() const override { return "vision"; }

 private:
  std::unique_ptr<vision::Vision> vision_;
};

class PublishPerception final : public PerceptionStage {
 public:
  explicit PublishPerception(Section<PerceptionBlackboard>& out) : out_(out) {}
  void resume(PerceptionCycle& c) override { c.perception = out_.read(); }
  void run(PerceptionCycle& c) override;
  const char* name() const override { return "perception"; }

 private:
  Section<PerceptionBlackboard>& out_;
};

// `clock`: the injected clock the team's packets are stamped on (utils/Clock.hpp). `recorded`
// (a replay with replay.teamandgame; may be null): the team, game and time recorded with the
// cycle's frame instead of the sections and the clock (issue 18).
class TeamAndGame final : public PerceptionStage {
 public:
  TeamAndGame(const Section<teamcomm::TeamData>& team, const Section<gc::GameInfo>& game, const rstime::Clock& clock,
              std::shared_ptr<const recording::RecordedInputs> recorded = nullptr)
      : team_(team), game_(game), clock_(clock), recorded_(std::move(recorded)) {}
  void run(PerceptionCycle& c) override;
  const char* name() const override { return "teamandgame"; }

 private:
  const Section<teamcomm::TeamData>& team_;
  const Section<gc::GameInfo>& game_;
  const rstime::Clock& clock_;
  std::shared_ptr<const recording::RecordedInputs> recorded_;
};

class Localisation final : public PerceptionStage {
 public:
  Localisation(const loc::LocalisationConfig& config, Section<loc::LocalisationState>& out);
  void run(PerceptionCycle& c) override;
  const char* name() const override { return "localisation"; }

 private:
  loc::Localiser localiser_;
  Section<loc::LocalisationState>& out_;
  std::unique_ptr<loc::LocalisationLog> log_;  // localisation.logfile, if set
};

class TeamReport final : public PerceptionStage {
 public:
  explicit TeamReport(Section<OwnState>& out) : out_(out), own_(out.read()) {}
  void run(PerceptionCycle& c) override;
  const char* name() const override { return "teamreport"; }

 private:
  Section<OwnState>& out_;
  OwnState own_;
};

class Behaviour final : public PerceptionStage {
 public:
  // `steer` (may be null): the taps' hook into the command before it goes to Motion (the
  // Off-Nao remote control, recording/PerceptionTap.hpp).
  Behaviour(const behaviour::StageSettings& settings, const ActionCommand::Body& defaultBody,
            const Section<ButtonPresses>& buttons, Section<BehaviourBlackboard>& out,
            std::shared_ptr<recording::PerceptionTap> steer = nullptr)
      : behaviour_(settings, defaultBody), buttons_(buttons), out_(out), state_(out.read()), steer_(std::move(steer)) {}
  void run(PerceptionCycle& c) override;
  const char* name() const override { return "behaviour"; }

 private:
  behaviour::BehaviourStage behaviour_;
  const Section<ButtonPresses>& buttons_;
  Section<BehaviourBlackboard>& out_;
  BehaviourBlackboard state_;
  std::shared_ptr<recording::PerceptionTap> steer_;
};

class Taps final : public PerceptionStage {
 public:
  explicit Taps(std::shared_ptr<recording::PerceptionTap> tap) : tap_(std::move(tap)) {}
  void run(PerceptionCycle& c) override;
  const char* name() const override { return "taps"; }

 private:
  std::shared_ptr<recording::PerceptionTap> tap_;
};

}  // namespace stage

// What runs: every stage in the order above; `off` names stages to leave out (debug.perception.off).
struct PerceptionStageSettings {
  kinematics::KinematicsConfig kinematics{};
  std::shared_ptr<kinematics::CameraCalibration> calibration;  // may be null
  std::shared_ptr<const vision::ColourTable> colourTable;  // null: no pixel vision
  vision::VisionParams visionParams{};                     // vision.edge.*, vision.regions.*, ...
  loc::LocalisationConfig localisation{};
  behaviour::StageSettings behaviour{};
  ActionCommand::Body defaultBody{};
  std::shared_ptr<recording::PerceptionTap> tap;  // may be null
  std::shared_ptr<const recording::RecordedInputs> recordedInputs;  // a replay's team and game; may be null
  std::vector<std::string> off;
};

// Throws std::invalid_argument on a name that is no stage's (debug.perception.off).
void checkPerceptionStageNames(const std::vector<std::string>& names);

// The wiring: which section each stage reads and writes. Throws std::invalid_argument on a name
// in `off` that is no stage.
std::vector<std::unique_ptr<PerceptionStage>> makePerceptionStages(Blackboard& bb, const rstime::Clock& clock,
                                                                   const PerceptionStageSettings& s);
