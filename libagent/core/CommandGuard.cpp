#include "core/CommandGuard.hpp"

#include <algorithm>
#include <cmath>

namespace libagent {

float CommandGuard::maxStep(std::size_t j) const {
  return body::Joints::limits[j].maxVelocity * cycleSeconds_;
}

void CommandGuard::apply(const GuardInput& in, const JointArray& prevAngles,
                         const JointArray& prevStiffnesses, const JointArray& measured,
                         JointArray& outAngles, JointArray& outStiffnesses,
                         AgentCounters& counters) const {
  for (std::size_t j = 0; j < body::Joints::NUM; ++j) {
    const auto& lim = body::Joints::limits[j];
    const bool wasStiff = prevStiffnesses[j] > 0.0f && std::isfinite(prevAngles[j]);
    float reference = wasStiff ? prevAngles[j] : measured[j];
    if (!std::isfinite(reference)) reference = std::clamp(0.0f, lim.min, lim.max);
    reference = std::clamp(reference, lim.min, lim.max);

    // Stiffness first: a limp joint's angle does not matter.
    float s = in.stiffnesses[j];
    if (std::isnan(s)) {
      ++counters.nanDropped;
      s = prevStiffnesses[j];
    } else if (s < 0.0f) {
      s = prevStiffnesses[j];  // JointValues: < 0 leaves the stiffness unchanged
    } else if (s > 1.0f) {
      ++counters.stiffnessClamped;
      s = 1.0f;
    }
    if (!(s >= 0.0f && s <= 1.0f)) s = 0.0f;  // never forward garbage, even held garbage
    outStiffnesses[j] = s;
    if (s == 0.0f) {  // limp: follow the measured angle, so re-stiffening does not jump
      outAngles[j] = std::isfinite(measured[j]) ? std::clamp(measured[j], lim.min, lim.max) : reference;
      continue;
    }

    float a = in.angles[j];
    if (std::isnan(a)) {
      ++counters.nanDropped;
      a = reference;
    } else if (a < lim.min || a > lim.max) {  // also catches +-inf
      ++counters.rangeClamped;
      a = std::clamp(a, lim.min, lim.max);
    }
    const float step = maxStep(j);
    // A tiny tolerance: a generator clipping at exactly the limit must not be counted.
    if (std::fabs(a - reference) > step * (1.0f + 1e-4f)) {
      ++counters.velocityClamped;
      a = reference + std::copysign(step, a - reference);
    }
    outAngles[j] = std::clamp(a, lim.min, lim.max);
  }
}

}  // namespace libagent
