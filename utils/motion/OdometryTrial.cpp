#include "OdometryTrial.hpp"

#include <cmath>

namespace motiontools {

using Body = ActionCommand::Body;

OdometryResult runOdometryLegs(RigOptions o, const std::function<void(SimRig&)>& prepare) {
  struct Plan {
    const char* name;
    double f, l, t, seconds;
  };
  const Plan plans[] = {{"forward", 60, 0, 0, 8},      {"backward", -40, 0, 0, 6},
                        {"left", 0, 30, 0, 6},         {"right", 0, -30, 0, 6},
                        {"turn left", 0, 0, 0.35, 5},  {"turn right", 0, 0, -0.35, 5},
                        {"arc", 40, 0, 0.15, 8},       {"omni", 30, 15, -0.1, 8}};
  const walk::FastWalkConfig& w = o.walk.fast;
  o.x = -1500;
  OdometryResult res;
  double rawF = 0, trueF = 0, rawB = 0, trueB = 0, rawL = 0, trueL = 0, rawT = 0, trueT = 0, rawTW = 0, trueTW = 0;
  for (const Plan& p : plans) {
    SimRig rig(o);
    if (prepare) prepare(rig);
    rig.run(bodyRequest(Body::STAND), 1.0);  // settle
    rig.resetOdometry();
    OdometryLeg leg;
    leg.name = p.name;
    leg.forward = p.f, leg.left = p.l, leg.turn = p.t;
    const sim::ObjectTruth a = rig.truth();
    double last = a.heading;
    sim::ObjectTruth prev = a;
    int ticks = 0;
    auto step = [&] {
      const sim::ObjectTruth n = rig.truth();
      leg.trueTurnRad += std::remainder(n.heading - last, 2 * M_PI);
      last = n.heading;
      if (++ticks % 50 == 0) leg.pathMm += std::hypot(n.x - prev.x, n.y - prev.y), prev = n;
      return leg.fell = leg.fell || rig.fallen();
    };
    rig.run(bodyRequest(Body::FAST, p.f, p.l, p.t), p.seconds, step);
    if (!leg.fell) rig.run(bodyRequest(Body::FAST), 1.5, step);  // let it stop and settle
    const sim::ObjectTruth b = rig.truth();
    // The true displacement in the start's robot frame.
    const double dx = b.x - a.x, dy = b.y - a.y;
    leg.trueX = dx * std::cos(a.heading) + dy * std::sin(a.heading);
    leg.trueY = -dx * std::sin(a.heading) + dy * std::cos(a.heading);
    const OdometryTrack& t = rig.track();
    leg.odoX = t.x, leg.odoY = t.y, leg.odoTurnRad = t.theta;
    leg.pathMm += std::hypot(b.x - prev.x, b.y - prev.y);
    leg.errorMm = std::hypot(t.x - leg.trueX, t.y - leg.trueY);
    const Odometry& sum = rig.odometry();
    leg.rawForward = sum.forward / w.forwardSlip(p.f);
    leg.rawLeft = sum.left / w.slipLeft;
    // The turn the feet's yaw made (before the slip), without the sideways step's own turn
    // compensation (turnPerLeft: moves the feet, not the robot, so it is in the odometry
    // unscaled). A leg on the spot is at the spot slip, a walking one at slipturn (its ramp
    // from standing, under slipturnwalkmm, is the approximation).
    leg.compensationRad = w.turnPerLeft * (-leg.rawLeft);
    const bool onSpot = p.f == 0 && p.l == 0;
    leg.rawTurn = (sum.turn - leg.compensationRad) / (onSpot ? w.turnSlip(0) : w.slipTurn);
    res.errorMm += leg.errorMm;
    res.pathMm += leg.pathMm;
    res.headingErrorRad += std::abs(leg.odoTurnRad - leg.trueTurnRad);
    res.turnedRad += std::abs(leg.trueTurnRad);
    res.fell = res.fell || leg.fell;
    if (p.l == 0 && p.t == 0 && p.f > 0) rawF += std::abs(leg.rawForward), trueF += std::abs(leg.trueX);
    if (p.l == 0 && p.t == 0 && p.f < 0) rawB += std::abs(leg.rawForward), trueB += std::abs(leg.trueX);
    if (p.f == 0 && p.t == 0) rawL += std::abs(leg.rawLeft), trueL += std::abs(leg.trueY);
    if (onSpot) rawT += std::abs(leg.rawTurn), trueT += std::abs(leg.trueTurnRad);
    if (p.t != 0 && !onSpot) rawTW += std::abs(leg.rawTurn), trueTW += std::abs(leg.trueTurnRad - leg.compensationRad);
    res.legs.push_back(leg);
  }
  res.slipForward = trueF / rawF;
  res.slipBackward = trueB / rawB;
  res.slipLeft = trueL / rawL;
  res.slipTurnSpot = trueT / rawT;
  res.slipTurnWalking = trueTW / rawTW;
  return res;
}

}  // namespace motiontools
