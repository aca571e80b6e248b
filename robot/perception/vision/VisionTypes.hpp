// What vision reports (§4.12-4.15), in the form localisation needs: everything robot-relative
// (Appendix A.2: mm, rad) with a covariance, plus the image evidence for the tools.
// Plain fixed-size data: a VisionFrame is filled in place each frame, never allocated.
#pragma once

#include <array>
#include <cstdint>

#include "perception/kinematics/CameraIntrinsics.hpp"
#include "perception/vision/Colour.hpp"
#include "types/Coords.hpp"

namespace vision {

struct ImageBox {
  int left = 0, top = 0, right = 0, bottom = 0;  // camera pixels, inclusive
};

// §4.14 the ball.
struct BallDetection {
  float centreU = 0, centreV = 0, radiusPx = 0;  // camera pixels
  RRCoord rr;                    // ground position of the ball's centre (kinematics, §4.14.3)
  bool rrValid = false;          // false when the centre's ray misses the ball-centre plane
  float radiusDistanceMm = 0;    // from the image radius, reduced to the feet (§4.14.3)
  int edgePoints = 0;
};

// §4.15.4 post identities: side (as seen from the field, facing the goal) and colour.
enum class PostSide : std::uint8_t { Left, Right, Either };

struct PostDetection {
  Colour colour = Blue;         // Blue or Yellow
  PostSide side = PostSide::Either;
  ImageBox box;                 // edge-based extent (§4.15.2)
  bool bottomSeen = false, topSeen = false;
  bool distanceFromWidth = false;  // false: kinematics on the base (§4.15.4)
  RRCoord rr;                   // the post's base
};

// §4.10 a field edge: the line in the image and, through the kinematics, on the ground.
struct FieldEdgeLine {
  float t1 = 0, t2 = 0, t3 = 0;  // t1 u + t2 v + t3 = 0 in camera pixels, (t1, t2) unit
  int inliers = 0;
  bool groundValid = false;
  // The ground line as its nearest point to the robot: distance (mm) and the heading of
  // that perpendicular (rad), with covariance in rr.var.
  RRCoord rr;
};

// §4.12 an edge point of a field line, robot-relative on the ground.
struct FieldLinePoint {
  float u = 0, v = 0;  // camera pixels (saliency accuracy, as the report accepts)
  RRCoord rr;
};

// §4.13 a robot: middle of the bottom of its region, and its band colour.
struct RobotDetection {
  Colour team = Red;  // Red or Blue
  ImageBox box;
  bool touchesBottom = false;  // the distance is then unreliable (§4.13.2)
  bool rrValid = false;
  RRCoord rr;
};

struct VisionFrame {
  static constexpr int MAX_POSTS = 2;             // §4.15.4
  static constexpr int MAX_EDGES = 2;             // §4.10
  static constexpr int MAX_FIELD_LINE_POINTS = 40;  // §4.12
  static constexpr int MAX_ROBOTS = 5;            // [C] MAX_NUM_ROBOTS

  kinematics::Camera camera = kinematics::Camera::Bottom;
  std::int64_t timestampUs = 0;
  bool ballSeen = false;
  BallDetection ball;
  int numPosts = 0;
  std::array<PostDetection, MAX_POSTS> posts;
  int numEdges = 0;
  std::array<FieldEdgeLine, MAX_EDGES> edges;
  int numLinePoints = 0;
  std::array<FieldLinePoint, MAX_FIELD_LINE_POINTS> linePoints;
  int numRobots = 0;
  std::array<RobotDetection, MAX_ROBOTS> robots;
};

}  // namespace vision
