// The geometry of §5.3's updates: what pose (or pose axes) one frame's landmarks imply.
// Pure functions of the observations, the field and (for the local updates) the current
// estimate, shared by the Kalman and the particle filter.
#pragma once

#include <Eigen/Core>
#include <array>

#include "perception/localisation/FieldLineMap.hpp"
#include "perception/localisation/FieldModel.hpp"
#include "perception/localisation/Observations.hpp"

namespace loc {

struct PoseFix {
  Eigen::Vector3f pose = Eigen::Vector3f::Zero();  // x, y mm, theta rad
  Eigen::Vector3f var = Eigen::Vector3f::Ones();   // per axis
  unsigned axes = 0;                               // which axes it fixes (Axis bits)
};

// §5.3.2.1 two posts of one goal seen at once: the robot is on the circle through them whose
// inscribed angle is the subtended one (2 r sin(subtended) = goal width), on the field side.
struct TwoPostCircle {
  Eigen::Vector2f centre, goalCentre, into;  // into: the unit normal from the goal into the field
  Eigen::Vector2f left, right;               // the posts, left and right facing the goal
  float radius = 0;
  float leftHeading = 0, rightHeading = 0;   // the observed robot-relative headings
  bool firstIsLeft = true;                   // the first post given is the left one
  // The robot's heading at a point of the circle, from the two posts' bearings.
  float headingAt(const Eigen::Vector2f& p) const;
};
bool twoPostCircle(const FieldModel& field, const PostObs& a, const PostObs& b, TwoPostCircle& out);

// §5.3.2.1 two posts of one goal: on the circle 2 r sin(subtended) = goal width; close range
// meets the circle around the nearer post, mid range the line from the goal centre towards the
// point the two distances give, far range fixes only x and theta. False when impossible.
bool twoPostFix(const LocalisationConfig& cfg, const FieldModel& field, const PostObs& a, const PostObs& b,
                PoseFix& out);

// §5.3.2.2 one post and one field edge: every post identity and edge gives one candidate pose
// (the edge fixes theta, the post the position); candidates off the carpet or disagreeing with
// the edge's distance or `extraEdge` are pruned. Returns how many are left (at most 8) in `out`.
int postEdgeHypotheses(const LocalisationConfig& cfg, const FieldModel& field, const PostObs& post,
                       const EdgeObs& edge, const EdgeObs* extraEdge, std::array<PoseFix, 8>& out);

// §5.3.1.1 the field edge whose expected orientation from heading `theta` is nearest the
// observed one, within 45 degrees; -1 if none.
int matchEdge(const FieldModel& field, float theta, const EdgeObs& e);

// §5.3.1.1 the pose axes a matched edge fixes: theta and x (goal line) or y (side line).
PoseFix edgeFix(const EdgeLine& line, const EdgeObs& e, const Eigen::Vector3f& estimate);

// §5.3.1.2 (the report's form) the chosen post's circle: the point on it nearest the estimate
// and the heading from there. Chooses among the candidates by position distance plus a
// weighted squared heading error. False if the post has no candidate.
bool singlePostFix(const LocalisationConfig& cfg, const FieldModel& field, const PostObs& p,
                   const Eigen::Vector3f& estimate, PoseFix& out);

// §5.3.1.3 field lines: the telescoping search around `estimate` (±20 cm and ±5 deg, then
// finer) for the pose whose transformed points lie best on the map, with inertia against moving
// along a line. Its variance comes from the cost's curvature at the best pose.
bool fieldLineFix(const LocalisationConfig& cfg, const FieldLineMap& map, const FrameObs& obs,
                  const Eigen::Vector3f& estimate, PoseFix& out);

// Mean squared map distance of the line points seen from `pose` (mm^2).
float lineCost(const FieldLineMap& map, const FrameObs& obs, float x, float y, float theta);

}  // namespace loc
