// kinematics_realdata: our bottom-camera pose from the logged joint angles against B-Human's
// own estimate in ../shared/data/bhuman2009/meta.json, frame by frame, and the distribution of
// the differences (camera height above the ground, camera pitch) on the frames where the robot
// stands on both feet and on all frames.
//
//   kinematics_realdata [--data DIR] [--frames]   (DIR: $RUNSWIFT_SHARED_DIR/data/bhuman2009)
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "BHumanLog.hpp"
#include "utils/options.hpp"

namespace {
constexpr double RAD2DEG = 180.0 / 3.14159265358979323846;

void printDistribution(const char* what, const std::vector<bhuman::Comparison>& cs, bool onlyStanding) {
  std::vector<double> dh, dp, dr;
  for (const auto& c : cs) {
    if (onlyStanding && !c.standing()) continue;
    dh.push_back(c.oursHeightMm - c.theirsHeightMm);
    dp.push_back((c.oursPitchRad - c.theirsPitchRad) * RAD2DEG);
    dr.push_back((c.oursRollRad - c.theirsRollRad) * RAD2DEG);
  }
  double biasH = 0, biasP = 0;
  for (double x : dh) biasH += x;
  for (double x : dp) biasP += x;
  if (!dh.empty()) {
    biasH /= static_cast<double>(dh.size());
    biasP /= static_cast<double>(dp.size());
  }
  const auto h = bhuman::distributionOfAbs(dh), p = bhuman::distributionOfAbs(dp),
             r = bhuman::distributionOfAbs(dr);
  std::printf("%-34s n=%3d  |dheight| median %.2f max %.2f mm (mean signed %+.2f)  "
              "|dpitch| median %.2f max %.2f deg (mean signed %+.2f)  |droll| median %.2f max %.2f deg\n",
              what, h.n, h.median, h.max, biasH, p.median, p.max, biasP, r.median, r.max);
}
}  // namespace

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  po::options_description desc("kinematics_realdata [options]");
  desc.add_options()("help,h", "this help")
      ("data", po::value<std::string>(), "the B-Human frames (default $RUNSWIFT_SHARED_DIR/data/bhuman2009)")
      ("frames", "also print each frame's comparison");
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("kinematics_realdata", argc, argv, desc, vm)) return *exit;
  try {
    const bool perFrame = vm.count("frames") > 0;
    const std::string dir = vm.count("data") ? vm["data"].as<std::string>() : bhuman::defaultDir();
    const auto frames = bhuman::loadFrames(dir);
    const kinematics::Kinematics k;  // default calibration: B-Human's robot is not ours
    std::vector<bhuman::Comparison> cs;
    for (const auto& f : frames)
      if (f.joints) cs.push_back(bhuman::compare(f, k));
    bhuman::markStill(frames, cs);
    if (perFrame) {
      std::printf("frame support both-down motion(rad) other-foot(mm,deg)  height ours/theirs (mm)  pitch ours/theirs (deg)\n");
      for (const auto& c : cs)
        std::printf("%5d %-7s %-9s %6.3f%s %6.1f %5.1f   %7.1f %7.1f (%+5.1f)   %6.2f %6.2f (%+5.2f)\n", c.index,
                    c.support == kinematics::SupportFoot::Left ? "left" : "right",
                    c.bothFeetDown ? "yes" : "no", c.jointMotionRad, c.standing() ? "*" : " ", c.otherFootHeightMm, c.otherFootTiltRad * RAD2DEG,
                    c.oursHeightMm, c.theirsHeightMm, c.oursHeightMm - c.theirsHeightMm,
                    c.oursPitchRad * RAD2DEG, c.theirsPitchRad * RAD2DEG,
                    (c.oursPitchRad - c.theirsPitchRad) * RAD2DEG);
    }
    std::printf("%zu frames, %zu with joint angles\n", frames.size(), cs.size());
    printDistribution("standing (both feet down, still):", cs, true);
    printDistribution("all frames with joints:", cs, false);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kinematics_realdata: %s\n", e.what());
    return 1;
  }
}
