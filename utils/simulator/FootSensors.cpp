#include "FootSensors.hpp"

#include <algorithm>

namespace sim {

std::array<double, 4> shareAmongFsrs(const FsrLayout& l, double x, double y, double force) {
  const double u = std::clamp((x - l.rearX) / (l.frontX - l.rearX), 0.0, 1.0);   // 1 = front
  const double v = std::clamp((y - l.rightY) / (l.leftY - l.rightY), 0.0, 1.0);  // 1 = left
  return {force * u * v, force * u * (1 - v), force * (1 - u) * v, force * (1 - u) * (1 - v)};
}

std::vector<float> sonarEchoes(std::vector<double> hits, std::size_t echoes, float minRange, float maxRange) {
  constexpr double SAME_OBJECT = 0.05;  // m
  std::sort(hits.begin(), hits.end());
  std::vector<float> out;
  double last = -1;
  for (double h : hits) {
    if (h < 0 || h > maxRange) continue;
    if (last >= 0 && h - last < SAME_OBJECT) {
      last = h;
      continue;
    }
    last = h;
    if (out.size() == echoes) break;
    out.push_back(std::max(static_cast<float>(h), minRange));
  }
  out.resize(echoes, maxRange);
  return out;
}

}  // namespace sim
