// The Overview tab's field (§3.2.2: "the absolute positions of objects the Nao perceives are
// displayed on a 2D field"): the transform between field mm (Appendix A.1) and widget pixels,
// and what to draw from a localisation estimate, as plain data the widget paints.
#pragma once

#include <array>
#include <vector>

#include "perception/localisation/LocalisationTypes.hpp"
#include "receiver/TeamData.hpp"

namespace offnao::tool {

struct PixelF {
  float x = 0, y = 0;
};

// The whole carpet (FieldGeometry FULL_LENGTH x FULL_WIDTH) fitted into width x height pixels,
// centred, aspect kept; +x to the right, +y up the screen.
class FieldTransform {
 public:
  FieldTransform(int width, int height);
  PixelF toPixel(float xMm, float yMm) const;
  PixelF toField(float px, float py) const;  // mm
  float scale() const { return scale_; }     // pixels per mm
  // Screen angle (degrees, clockwise as Qt's rotate) of a field heading (rad, anticlockwise).
  static float screenDegrees(float headingRad);

 private:
  float scale_, cx_, cy_;
};

// The k-sigma ellipse of a 2x2 covariance (row-major [xx xy; yx yy], mm^2).
struct Ellipse {
  float semiMajor = 0, semiMinor = 0;  // mm
  float angleRad = 0;                  // of the major axis, anticlockwise from +x
};
Ellipse covarianceEllipse(float xx, float xy, float yy, float k = 2);

// Everything the field view draws, in field mm.
struct FieldScene {
  AbsCoord pose{};
  Ellipse poseEllipse;  // 2 sigma of the pose's (x, y)
  bool converged = false;
  bool ballValid = false, teamBallValid = false;
  float ballX = 0, ballY = 0, teamBallX = 0, teamBallY = 0;
  struct Obstacle {
    float x = 0, y = 0, radius = 0;  // mm; radius: 2 sigma, at least a robot's 150
    loc::ObstacleType type = loc::ObstacleType::Unknown;
  };
  std::vector<Obstacle> obstacles;
  // What a team-mate's newest packet said (§3.4.2: its pose, its ball, fallen/penalised; the
  // packet has no role), for the team-mates the robot counted as present.
  struct Teammate {
    int player = 0;
    float x = 0, y = 0, theta = 0;  // its own estimate, field mm and rad
    bool ballValid = false;         // it has seen the ball (any age; ballAgeS says how long ago)
    float ballX = 0, ballY = 0, ballAgeS = 0;
    bool fallen = false, penalised = false;
    int action = 0;                 // ActionCommand::Body::ActionType it reports
  };
  std::vector<Teammate> teammates;
};
FieldScene fieldScene(const loc::LocalisationState& l);
// With the team-mates of `team` (a perception record's, 1.1 on); `nowUs`: the time the record's
// cycle aged them by (PerceptionRecord::teamNowUs).
FieldScene fieldScene(const loc::LocalisationState& l, const teamcomm::TeamData& team, std::int64_t nowUs);

}  // namespace offnao::tool
