#include "KickTrial.hpp"

#include <cmath>

#include "motion/walk/KickGenerator.hpp"
#include "motion/walk/SlowWalkGenerator.hpp"

namespace motiontools {

using Body = ActionCommand::Body;

KickSpec::Kind kickKind(const std::string& name, const std::string& what) {
  if (name == "forward") return KickSpec::Kind::Forward;
  if (name == "side") return KickSpec::Kind::Side;
  if (name == "backward") return KickSpec::Kind::Backward;
  throw std::invalid_argument(what + " '" + name + "': must be forward, side or backward");
}

bool kickAsSlow(const std::string& name, const std::string& what) {
  if (name == "kick" || name == "slow") return name == "slow";
  throw std::invalid_argument(what + " '" + name + "': must be kick or slow");
}

std::string kickName(const KickSpec& k) {
  std::string s = k.kind == KickSpec::Kind::Forward ? "forward" : k.kind == KickSpec::Kind::Side ? "side" : "backward";
  if (k.asSlow && k.kind != KickSpec::Kind::Backward) s += "/slow";
  if (!k.rightFoot) s += "/left";
  return s;
}

std::array<double, 2> kickBallSpot(const KickSpec& k) {
  using Gen = walk::KickGenerator::Kind;
  if (k.kind == KickSpec::Kind::Backward) {
    const Eigen::Vector2d b = walk::SlowWalkGenerator::backwardBallSpot(k.rightFoot);
    return {b.x(), b.y()};
  }
  return walk::KickGenerator::ballSpot(k.kind == KickSpec::Kind::Forward
                                           ? (k.rightFoot ? Gen::ForwardRight : Gen::ForwardLeft)
                                           : (k.rightFoot ? Gen::SideRight : Gen::SideLeft));
}

KickResult runKickTrial(RigOptions o, const KickSpec& k, std::mt19937& rng) {
  const bool back = k.kind == KickSpec::Kind::Backward, forward = k.kind == KickSpec::Kind::Forward;
  const std::array<double, 2> spot = kickBallSpot(k);
  std::uniform_real_distribution<double> u(-k.ballErrorMm, k.ballErrorMm);
  // Room to roll: forward kicks from the own half towards +x, backward ones from the other
  // half towards -x, side kicks from the side line.
  o.x = forward ? -2000 : back ? 2000 : 0;
  o.y = forward || back ? 0 : (k.rightFoot ? 1500 : -1500);
  o.seed = static_cast<unsigned>(rng());
  SimRig rig(o);
  const ActionCommand::All stand = bodyRequest(Body::STAND);
  rig.run(stand, 1.0);
  KickResult res;
  const sim::ObjectTruth r = rig.truth();
  res.bx = spot[0] + u(rng);
  res.by = spot[1] + u(rng);
  const double c = std::cos(r.heading), s = std::sin(r.heading);
  rig.placeBallInRobotFrame(res.bx, res.by);
  rig.run(stand, 0.2);
  const sim::ObjectTruth b0 = rig.world().ballTruth();
  ActionCommand::All kick;
  kick.body.actionType = k.asSlow || back ? Body::SLOW : Body::KICK;
  kick.body.forward = static_cast<std::int32_t>(std::lround(res.bx));
  kick.body.left = static_cast<std::int32_t>(std::lround(res.by));
  // Appendix A.4: the direction to kick, 0 ahead, +-pi behind.
  const double want = forward ? 0 : back ? M_PI : (k.rightFoot ? -M_PI / 2 : M_PI / 2);
  kick.body.turn = static_cast<float>(want);
  kick.body.power = static_cast<float>(k.power);
  int ticks = 0;
  // The backward kick steps first and takes several seconds (kick.backlifttime 0.8 adds 5 x
  // 0.3 s to its lift, over, down and replace); 15 s as SlowWalkTest gives it. The others end
  // well within 6.
  rig.run(kick, back ? 15.0 : 6.0, [&] { return ++ticks > 10 && !rig.tree().isActive(); });
  res.fell = rig.fallen();
  // Stand and let the ball roll out.
  rig.run(stand, 12.0, [&] {
    res.fell = res.fell || rig.fallen();
    const sim::ObjectTruth b = rig.world().ballTruth();
    return std::hypot(b.vx, b.vy) < 2;
  });
  const sim::ObjectTruth b1 = rig.world().ballTruth();
  // Displacement in the robot's frame at the kick.
  const double dx = b1.x - b0.x, dy = b1.y - b0.y;
  const double fx = dx * c + dy * s, fy = -dx * s + dy * c;
  res.distanceMm = std::hypot(fx, fy);
  res.directionDeg = std::remainder(std::atan2(fy, fx) - want, 2 * M_PI) * 180 / M_PI;
  return res;
}

}  // namespace motiontools
