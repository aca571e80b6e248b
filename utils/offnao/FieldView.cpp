#include "FieldView.hpp"

#include <algorithm>
#include <cmath>

#include "perception/kinematics/CameraGeometry.hpp"
#include "types/FieldGeometry.hpp"

namespace offnao::tool {

FieldTransform::FieldTransform(int width, int height)
    : scale_(std::min(static_cast<float>(width) / field::FULL_LENGTH, static_cast<float>(height) / field::FULL_WIDTH)),
      cx_(0.5f * static_cast<float>(width)),
      cy_(0.5f * static_cast<float>(height)) {}

PixelF FieldTransform::toPixel(float xMm, float yMm) const { return {cx_ + scale_ * xMm, cy_ - scale_ * yMm}; }

PixelF FieldTransform::toField(float px, float py) const { return {(px - cx_) / scale_, (cy_ - py) / scale_}; }

float FieldTransform::screenDegrees(float headingRad) { return -headingRad * 180.0f / 3.14159265f; }

Ellipse covarianceEllipse(float xx, float xy, float yy, float k) {
  const float mean = 0.5f * (xx + yy), d = 0.5f * (xx - yy);
  const float r = std::sqrt(d * d + xy * xy);
  const float l1 = std::max(0.0f, mean + r), l2 = std::max(0.0f, mean - r);
  Ellipse e;
  e.semiMajor = k * std::sqrt(l1);
  e.semiMinor = k * std::sqrt(l2);
  e.angleRad = 0.5f * std::atan2(2 * xy, xx - yy);
  return e;
}

FieldScene fieldScene(const loc::LocalisationState& l) {
  FieldScene s;
  s.pose = l.pose;
  s.converged = l.converged;
  s.poseEllipse = covarianceEllipse(l.pose.var[0], l.pose.var[1], l.pose.var[4]);
  s.ballValid = l.ballEgo.valid;
  s.ballX = l.ballEgo.x;
  s.ballY = l.ballEgo.y;
  s.teamBallValid = l.ballTeam.valid;
  s.teamBallX = l.ballTeam.x;
  s.teamBallY = l.ballTeam.y;
  for (int i = 0; i < std::min(l.numObstacles, loc::LocalisationState::MAX_OBSTACLES); ++i) {
    const auto& o = l.obstacles[static_cast<std::size_t>(i)];
    const auto f = kinematics::robotToField(l.pose, {o.x, o.y, 0});  // obstacles are robot-relative (§5.7)
    s.obstacles.push_back({f.x, f.y, std::max(150.0f, 2 * std::sqrt(std::max(0.0f, o.var))), o.type});
  }
  return s;
}

FieldScene fieldScene(const loc::LocalisationState& l, const teamcomm::TeamData& team, std::int64_t nowUs) {
  FieldScene s = fieldScene(l);
  for (std::size_t n = 1; n < team.mates.size(); ++n) {
    const teamcomm::Teammate& m = team.mates[n];
    if (!m.present) continue;
    FieldScene::Teammate t;
    t.player = static_cast<int>(n);
    t.x = m.packet.pose[0];
    t.y = m.packet.pose[1];
    t.theta = m.packet.pose[2];
    const rstime::Microseconds ballAge = m.ballAgeUs(nowUs);
    t.ballValid = ballAge >= 0;
    t.ballX = m.packet.ball[0];
    t.ballY = m.packet.ball[1];
    t.ballAgeS = t.ballValid ? static_cast<float>(ballAge) / 1e6f : 0;
    t.fallen = (m.packet.flags & teamcomm::kFlagFallen) != 0;
    t.penalised = (m.packet.flags & teamcomm::kFlagPenalised) != 0;
    t.action = m.packet.action;
    s.teammates.push_back(t);
  }
  return s;
}

}  // namespace offnao::tool
