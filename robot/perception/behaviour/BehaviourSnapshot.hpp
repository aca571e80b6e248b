// What behaviour may read (§7.3), copied once per Perception cycle from the blackboard sections
// and handed to Python read-only: Motion's sensors and running action, this cycle's kinematics
// and vision, localisation's pose, balls and obstacles, the GameController's game and the
// team-mates' packets. Plain data: Python gets a copy, never a pointer into the blackboard.
//
// And what behaviour returns: the ActionCommand Motion executes (body, head, LEDs) plus the
// camera Perception streams next (the Nao V3 streams one camera at a time, §7.5.2).
#pragma once

#include <array>
#include <cstdint>

#include "gamecontroller/GameInfo.hpp"
#include "perception/kinematics/Kinematics.hpp"
#include "perception/localisation/LocalisationTypes.hpp"
#include "perception/vision/VisionTypes.hpp"
#include "receiver/TeamData.hpp"
#include "types/ActionCommand.hpp"
#include "types/ButtonPresses.hpp"
#include "types/Odometry.hpp"
#include "types/SensorValues.hpp"
#include "utils/time.hpp"

namespace behaviour {

// One team-mate as behaviour sees it (§7.6.1: state only, no messages), its ages on our clock.
struct Mate {
  bool present = false;     // heard within receiver.timeout
  int player = 0;
  AbsCoord pose{};          // mm, rad, covariance
  bool ballKnown = false;   // it has seen the ball
  float ballX = 0, ballY = 0;  // mm, field frame
  float ballDistance = 0;   // mm, its robot-relative distance to the ball
  float ballHeading = 0;    // rad
  float ballAgeS = -1;      // s since it saw the ball; -1 never
  float ageS = 0;           // s since it sent the packet
  ActionCommand::Body::ActionType action = ActionCommand::Body::NONE;
  bool fallen = false;
  bool penalised = false;
};

struct Snapshot {
  rstime::Microseconds nowUs = 0;  // Motion's newest sensor stamp (the lockstep clock too)
  std::uint64_t cycle = 0;         // Perception cycles so far
  int playerNumber = 0;
  int teamNumber = 0;

  // Motion (§6.3): sensors, the action it is running, its odometry, the chest gestures.
  SensorValues sensors{};
  ActionCommand::Body::ActionType activeAction = ActionCommand::Body::NONE;
  Odometry odometry{};
  ButtonPresses buttons{};

  // Perception: this cycle's kinematics (§4.3) and, when a frame came, what vision saw in it.
  kinematics::RobotGeometry geometry{};
  bool newFrame = false;
  vision::VisionFrame vision{};

  loc::LocalisationState localisation{};  // chapter 5
  gc::GameInfo game{};                    // §3.4.1
  std::array<Mate, teamcomm::kMaxPlayer + 1> mates{};  // [player number]; [0] unused

  ActionCommand::All lastCommand{};  // what behaviour asked for last cycle
};

// Behaviour's answer for one cycle.
struct Request {
  ActionCommand::All command{};
  kinematics::Camera camera = kinematics::Camera::Top;  // the camera to stream next
};

}  // namespace behaviour
