#include "perception/behaviour/Snapshot.hpp"

namespace behaviour {

void fillSnapshot(const SnapshotInputs& in, Snapshot& out) {
  ++out.cycle;
  out.playerNumber = in.playerNumber;
  out.teamNumber = in.teamNumber;
  if (in.motion) {
    out.nowUs = in.motion->sensorTimestamp;
    out.sensors = in.motion->sensors;
    out.activeAction = in.motion->activeAction;
    out.odometry = in.motion->odometry;
  }
  if (in.buttons) out.buttons = *in.buttons;
  if (in.perception) {
    out.geometry = in.perception->geometry;
    out.vision = in.perception->vision;
  }
  out.newFrame = in.newFrame;
  if (in.localisation) out.localisation = *in.localisation;
  if (in.game) out.game = *in.game;
  if (in.lastCommand) out.lastCommand = *in.lastCommand;
  if (in.team) {
    for (std::size_t p = 1; p < out.mates.size(); ++p) {
      const teamcomm::Teammate& t = in.team->mates[p];
      Mate& m = out.mates[p];
      m = Mate{};
      m.player = static_cast<int>(p);
      if (!t.present) continue;
      const teamcomm::TeamPacket& k = t.packet;
      m.present = true;
      m.pose.x = k.pose[0];
      m.pose.y = k.pose[1];
      m.pose.theta = k.pose[2];
      m.pose.var = {k.poseVar[0], k.poseVar[1], k.poseVar[2], k.poseVar[1], k.poseVar[3],
                    k.poseVar[4], k.poseVar[2], k.poseVar[4], k.poseVar[5]};
      const rstime::Microseconds ballAge = t.ballAgeUs(in.teamClockNowUs);
      m.ballKnown = ballAge >= 0;
      m.ballAgeS = ballAge >= 0 ? static_cast<float>(ballAge) / 1e6f : -1.0f;
      m.ballX = k.ball[0];
      m.ballY = k.ball[1];
      m.ballDistance = k.ballRr[0];
      m.ballHeading = k.ballRr[1];
      m.ageS = static_cast<float>(t.ageUs(in.teamClockNowUs)) / 1e6f;
      m.action = k.action < ActionCommand::Body::NUMBER_OF_ACTION_TYPES
                     ? static_cast<ActionCommand::Body::ActionType>(k.action)
                     : ActionCommand::Body::NONE;
      m.fallen = (k.flags & teamcomm::kFlagFallen) != 0;
      m.penalised = (k.flags & teamcomm::kFlagPenalised) != 0;
    }
  }
}

}  // namespace behaviour
