#include "motion/generator/Poses.hpp"

#include <algorithm>

#include "types/Coords.hpp"

namespace poses {

std::array<float, body::Joints::NUM> stand() {
  using namespace body::Joints;
  std::array<float, NUM> a{};
  a[LShoulderPitch] = a[RShoulderPitch] = units::deg2rad(90);
  a[LHipPitch] = a[RHipPitch] = units::deg2rad(-30);
  a[LKneePitch] = a[RKneePitch] = units::deg2rad(60);
  a[LAnklePitch] = a[RAnklePitch] = units::deg2rad(-30);
  clampToLimits(a);  // shoulder and elbow roll 0 lie just outside the V3.2 ranges
  return a;
}

void clampToLimits(std::array<float, body::Joints::NUM>& angles) {
  for (std::size_t j = 0; j < body::Joints::NUM; ++j)
    angles[j] = std::clamp(angles[j], body::Joints::limits[j].min, body::Joints::limits[j].max);
}

}  // namespace poses
