// What this robot tells its team-mates and the GameController about itself (§3.4.2): the
// blackboard section the team transmitter reads, written by Localisation/Behaviour. The v18
// GameController status packet reads the same section (pose, ball, fallen).
#pragma once

#include <cstdint>

#include "types/ActionCommand.hpp"
#include "types/Coords.hpp"
#include "utils/time.hpp"

struct OwnState {
  AbsCoord pose{};     // our field pose with its covariance (mm, rad)
  AbsCoord ballAbs{};  // the ball on the field (x, y, covariance; theta unused)
  RRCoord ballRr{};    // the ball relative to us (distance, heading, covariance)
  rstime::Microseconds ballSeenUs = 0;  // the last sighting's frame stamp (the injected clock); 0 never seen
  ActionCommand::Body::ActionType action = ActionCommand::Body::NONE;  // what we are running
  bool fallen = false;
};
