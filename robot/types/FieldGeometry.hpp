// The 2010 SPL field (field frame of Appendix A.1: mm, origin at the centre, +x towards the
// opponent goal, +y left). The report does not write the dimensions down (digest §3.1); these
// are the 2010 code release's SPLDefs values (digest §3.2). Those "include line width": a length
// is measured between the outer edges of the lines, so a line's centre sits half a line width
// inside it. Self-contained (no project includes) so the simulator, vision, localisation and the
// kinematics overlays all draw the same field.
#pragma once

#include <array>

namespace field {

// Digest §3.2 (SPLDefs.hpp), all mm.
inline constexpr float LINE_WIDTH = 50;
inline constexpr float LENGTH = 6050;       // outer edge to outer edge of the goal lines
inline constexpr float WIDTH = 4050;        // outer edge to outer edge of the side lines
inline constexpr float LENGTH_OFFSET = 675;  // goal line to carpet end (SPL spec; UNSW's lab had 380)
inline constexpr float WIDTH_OFFSET = 80;    // side line to carpet end (as the 2010 code)
inline constexpr float GOAL_BOX_WIDTH = 2250;   // along y, outer edges
inline constexpr float GOAL_BOX_LENGTH = 650;   // along x, goal line's outer edge to box line's outer edge
inline constexpr float MARKER_SIZE = 100;       // the penalty cross's arm length
inline constexpr float MARKER_CENTER_X = 1200;  // penalty marks at x = +-1200
inline constexpr float CENTER_CIRCLE_DIAMETER = 1250;  // outer edge
inline constexpr float GOAL_POST_DIAMETER = 100;
inline constexpr float GOAL_BAR_DIAMETER = 50;
inline constexpr float GOAL_POST_HEIGHT = 800;
inline constexpr float GOAL_WIDTH = 1400;  // post centre to post centre
inline constexpr float GOAL_SUPPORT_SIZE = 400;
inline constexpr float BALL_RADIUS = 28;  // §3.1: the standard ball

// Derived positions of line centres.
inline constexpr float HALF_LINE = LINE_WIDTH / 2;
inline constexpr float GOAL_LINE_X = LENGTH / 2 - HALF_LINE;    // 3000
inline constexpr float SIDE_LINE_Y = WIDTH / 2 - HALF_LINE;     // 2000
inline constexpr float GOAL_BOX_X = LENGTH / 2 - GOAL_BOX_LENGTH + HALF_LINE;  // 2400
inline constexpr float GOAL_BOX_Y = GOAL_BOX_WIDTH / 2 - HALF_LINE;            // 1100
inline constexpr float CENTER_CIRCLE_RADIUS = CENTER_CIRCLE_DIAMETER / 2 - HALF_LINE;  // 600
// The 2010 code puts the post centres at FIELD_LENGTH/2 - 50: the post's back touches the goal
// line's outer edge.
inline constexpr float GOAL_POST_X = LENGTH / 2 - GOAL_POST_DIAMETER / 2;  // 2975
inline constexpr float GOAL_POST_Y = GOAL_WIDTH / 2;                       // 700
inline constexpr float FULL_LENGTH = LENGTH + 2 * LENGTH_OFFSET;
inline constexpr float FULL_WIDTH = WIDTH + 2 * WIDTH_OFFSET;

// A straight line marking, centre line to centre line.
struct LineSegment {
  float x1, y1, x2, y2;  // mm
};

// Every straight line marking: 2 goal lines, 2 side lines, the halfway line, and 3 lines per
// goal box. The penalty crosses are two short segments each.
inline constexpr std::array<LineSegment, 15> lineSegments() {
  constexpr float X = GOAL_LINE_X, Y = SIDE_LINE_Y, BX = GOAL_BOX_X, BY = GOAL_BOX_Y;
  constexpr float M = MARKER_CENTER_X, H = MARKER_SIZE / 2;
  return {{
      {-X, -Y, X, -Y},    // right side line
      {-X, Y, X, Y},      // left side line
      {-X, -Y, -X, Y},    // own goal line
      {X, -Y, X, Y},      // opponent goal line
      {0, -Y, 0, Y},      // halfway line
      {-X, -BY, -BX, -BY}, {-BX, -BY, -BX, BY}, {-BX, BY, -X, BY},  // own goal box
      {X, -BY, BX, -BY},   {BX, -BY, BX, BY},   {BX, BY, X, BY},    // opponent goal box
      {-M - H, 0, -M + H, 0}, {-M, -H, -M, H},  // own penalty cross
      {M - H, 0, M + H, 0},   {M, -H, M, H},    // opponent penalty cross
  }};
}

struct Point {
  float x, y;  // mm
};
// The centre circle is centred on the origin with CENTER_CIRCLE_RADIUS (line centre).
inline constexpr Point CENTER_CIRCLE_CENTRE{0, 0};
// Goal post centres on the ground: [0] and [1] the opponent goal (left then right as seen from
// the field centre), [2] and [3] our own.
inline constexpr std::array<Point, 4> goalPosts() {
  return {{{GOAL_POST_X, GOAL_POST_Y},
           {GOAL_POST_X, -GOAL_POST_Y},
           {-GOAL_POST_X, -GOAL_POST_Y},
           {-GOAL_POST_X, GOAL_POST_Y}}};
}

}  // namespace field
