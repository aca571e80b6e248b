// One frame's landmark observations in the form the pose filters use, after the sanity checks
// (NaN, impossible distances, unknown colours and §5.4.2 false edges at post bases are gone).
#pragma once

#include <array>
#include <cstdint>

#include "perception/localisation/LocalisationConfig.hpp"
#include "perception/vision/VisionTypes.hpp"

namespace loc {

struct PostObs {
  vision::Colour colour = vision::Blue;
  vision::PostSide side = vision::PostSide::Either;
  float d = 0, h = 0;        // mm, rad: robot-relative base of the post
  float varD = 0, varH = 0;  // mm^2, rad^2
  bool dFromWidth = false;   // the base was not seen: d is from the post's width (§4.15.4)
};

struct EdgeObs {
  float d = 0, phi = 0;      // mm, rad: foot of the perpendicular from the robot
  float varD = 0, varH = 0;
};

struct LinePointObs {
  float x = 0, y = 0;        // mm, robot-relative
};

struct FrameObs {
  std::int64_t stampUs = 0;
  int numPosts = 0;
  std::array<PostObs, vision::VisionFrame::MAX_POSTS> posts{};
  int numEdges = 0;
  std::array<EdgeObs, vision::VisionFrame::MAX_EDGES> edges{};
  int numLinePoints = 0;
  std::array<LinePointObs, vision::VisionFrame::MAX_FIELD_LINE_POINTS> linePoints{};
};

// Copies the usable landmark detections of `f` into `out`; returns how many were dropped as
// bad input (non-finite, negative variance, beyond any field, unknown post colour). Drops
// edges that pass through a post's base (§5.4.2) and two edges that cannot both be field
// edges in one view (not near-perpendicular, §5.5 "sanitised first") without counting them.
int sanitise(const vision::VisionFrame& f, const LocalisationConfig& cfg, FrameObs& out);

}  // namespace loc
