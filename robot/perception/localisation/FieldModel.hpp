// The landmarks localisation measures against, from the one set of field constants
// (types/FieldGeometry.hpp): the four goal posts by colour and side, and the four field edges
// (the end of the green carpet, §5.3.1.1) as lines n . p = c with n the outward normal.
#pragma once

#include <array>

#include "perception/localisation/LocalisationConfig.hpp"
#include "perception/vision/VisionTypes.hpp"
#include "types/FieldGeometry.hpp"

namespace loc {

struct EdgeLine {
  float normal;  // rad: direction of the outward normal in the field frame (0, pi/2, pi, -pi/2)
  float nx, ny;  // its unit vector
  float c;       // mm: the line is nx x + ny y = c
  bool goalLine; // across the field's length (x = const) rather than beside it
  // Perpendicular distance from (x, y) to the line, positive inside the field.
  float distance(float x, float y) const { return c - (nx * x + ny * y); }
};

class FieldModel {
 public:
  explicit FieldModel(const LocalisationConfig& cfg);

  // The goal at +x, the one we attack: localisation.opponentgoal at first, then what the
  // GameController says (the teams change ends at half time).
  vision::Colour opponent() const { return opponent_; }
  void setOpponent(vision::Colour c) { opponent_ = c; }

  // The posts a detection may be (§4.15.4): one for a known side, two for Either.
  // Returns how many were written to `out`.
  int candidates(vision::Colour colour, vision::PostSide side, std::array<field::Point, 2>& out) const;
  // The goal of that colour: its centre and the unit vector from it into the field.
  field::Point goalCentre(vision::Colour c) const;
  float intoField(vision::Colour c) const;  // +1 or -1 along x
  field::Point post(vision::Colour c, vision::PostSide side) const;  // side: Left or Right

  const std::array<EdgeLine, 4>& edges() const { return edges_; }
  // Inside the carpet, with a margin (mm) that may be negative to shrink it.
  bool onCarpet(float x, float y, float margin = 0) const;
  // Where a robot may be: inside the field lines and localisation.playmargin beyond them.
  bool inPlay(float x, float y) const;
  float halfPlayX() const { return playX_; }
  float halfPlayY() const { return playY_; }
  float halfCarpetX() const { return halfX_; }
  float halfCarpetY() const { return halfY_; }

 private:
  vision::Colour opponent_;
  float halfX_, halfY_;
  float playX_, playY_;
  std::array<EdgeLine, 4> edges_;
};

}  // namespace loc
