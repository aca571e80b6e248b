#include "perception/localisation/FieldModel.hpp"

#include <algorithm>
#include <cmath>

namespace loc {

FieldModel::FieldModel(const LocalisationConfig& cfg)
    : opponent_(cfg.opponentGoal),
      halfX_(field::LENGTH / 2 + cfg.edgeLengthOffsetMm),
      halfY_(field::WIDTH / 2 + cfg.edgeWidthOffsetMm),
      playX_(std::min(halfX_, field::LENGTH / 2 + cfg.playMarginMm)),
      playY_(std::min(halfY_, field::WIDTH / 2 + cfg.playMarginMm)) {
  const float pi = units::PI;
  edges_ = {{{0, 1, 0, halfX_, true},
             {pi, -1, 0, halfX_, true},
             {pi / 2, 0, 1, halfY_, false},
             {-pi / 2, 0, -1, halfY_, false}}};
}

float FieldModel::intoField(vision::Colour c) const { return c == opponent_ ? -1.0f : 1.0f; }

field::Point FieldModel::goalCentre(vision::Colour c) const {
  return {c == opponent_ ? field::GOAL_POST_X : -field::GOAL_POST_X, 0};
}

// FieldGeometry's goalPosts(): [0] opponent left, [1] opponent right, [2] own left, [3] own
// right, "left" as seen from the field facing that goal (as vision names them, §4.15.4).
field::Point FieldModel::post(vision::Colour c, vision::PostSide side) const {
  const auto posts = field::goalPosts();
  const int base = c == opponent_ ? 0 : 2;
  return posts[static_cast<std::size_t>(base + (side == vision::PostSide::Right ? 1 : 0))];
}

int FieldModel::candidates(vision::Colour colour, vision::PostSide side, std::array<field::Point, 2>& out) const {
  if (colour != vision::Blue && colour != vision::Yellow) return 0;
  if (side == vision::PostSide::Either) {
    out[0] = post(colour, vision::PostSide::Left);
    out[1] = post(colour, vision::PostSide::Right);
    return 2;
  }
  out[0] = post(colour, side);
  return 1;
}

bool FieldModel::inPlay(float x, float y) const { return std::abs(x) <= playX_ && std::abs(y) <= playY_; }

bool FieldModel::onCarpet(float x, float y, float margin) const {
  return std::abs(x) <= halfX_ + margin && std::abs(y) <= halfY_ + margin;
}

}  // namespace loc
