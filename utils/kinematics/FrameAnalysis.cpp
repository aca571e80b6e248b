#include "FrameAnalysis.hpp"

#include <cmath>

namespace bhuman {

using namespace kinematics;

namespace {
constexpr float DEG = 3.14159265f / 180;
}

FrameResult analyse(const Frame& f, const YuyvFrame& image, float hfovDeg, const FieldLineMap& map,
                    float pitchOffsetDeg, const AbsCoord* start) {
  CameraIntrinsics in;
  in.horizontalFovRad = hfovDeg * DEG;
  KinematicsConfig config;
  config.cameraOffsetYBottom = pitchOffsetDeg;
  const Kinematics k(config, in, in);
  FrameResult r;
  r.comparison = compare(f, k);
  k.update(*f.joints, r.comparison.support, r.geometry);
  const CameraGeometry& cam = r.geometry.cameraOf(Camera::Bottom);
  r.points = extractLinePoints(image, cam);
  const LineSupport support(image, cam);
  r.fit = start ? refinePose(r.points, map, *start) : fitPose(r.points, map, &support);
  return r;
}

PitchFit fitPitch(const Frame& f, const YuyvFrame& image, float hfovDeg, const FieldLineMap& map) {
  const FrameResult base = analyse(f, image, hfovDeg, map);
  PitchFit p;
  p.oursDeg = base.comparison.oursPitchRad / DEG;
  p.theirsDeg = base.comparison.theirsPitchRad / DEG;
  p.rmsOursMm = p.rmsFittedMm = base.fit.robustRmsMm;
  p.pose = base.fit.pose;
  float bestOffset = 0;
  for (float step : {0.5f, 0.1f, 0.02f}) {
    const float centre = bestOffset;
    for (int k = -5; k <= 5; ++k) {
      const float off = centre + static_cast<float>(k) * step;
      if (k == 0 || std::abs(off) > 6) continue;
      const FrameResult r = analyse(f, image, hfovDeg, map, off, &p.pose);
      if (r.fit.robustRmsMm < p.rmsFittedMm) {
        p.rmsFittedMm = r.fit.robustRmsMm;
        bestOffset = off;
        p.pose = r.fit.pose;
      }
    }
  }
  p.linesDeg = p.oursDeg + bestOffset;
  return p;
}

}  // namespace bhuman
