// §5.3.1.3 the field-line map: a precomputed 1 cm grid over the carpet whose cells hold the
// squared distance to the nearest line (the straight lines, the centre circle and the penalty
// crosses), so the likelihood of a pose is a table look-up per observed line point.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace loc {

class FieldLineMap {
 public:
  static constexpr float CELL_MM = 10;  // §5.3.1.3: 1 cm

  // Covers |x| <= halfX, |y| <= halfY (mm). Squared distances are clipped at clipMm^2.
  FieldLineMap(float halfX, float halfY, float clipMm);
  // One map per geometry for the whole process (building it takes a few ms).
  static std::shared_ptr<const FieldLineMap> shared(float halfX, float halfY, float clipMm);

  // Squared distance (mm^2) from (x, y) to the nearest line; clip^2 off the map or for NaN.
  float sqDistance(float x, float y) const {
    const float fx = (x + halfX_) * (1 / CELL_MM), fy = (y + halfY_) * (1 / CELL_MM);
    if (!(fx >= 0 && fy >= 0 && fx < static_cast<float>(cols_) && fy < static_cast<float>(rows_))) return clipSq_;
    const std::size_t i = static_cast<std::size_t>(fy) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(fx);
    return static_cast<float>(cells_[i]) * unit_;
  }
  float clipSq() const { return clipSq_; }
  float halfX() const { return halfX_; }
  float halfY() const { return halfY_; }

 private:
  float halfX_, halfY_, clipSq_, unit_;
  int cols_, rows_;
  std::vector<std::uint16_t> cells_;  // squared distance in units of unit_ mm^2
};

}  // namespace loc
