// The command-line options the vision tools share, in one wording and one type, for
// options::parseToolCommandLine (issue 12: one command-line parser for every tool).
#pragma once

#include <boost/program_options.hpp>
#include <stdexcept>
#include <string>

#include "perception/vision/VisionParams.hpp"

namespace vision::tools {

// --help, --frames DIR and, with `table`, --table FILE.ctable (both required).
inline void addFrameOptions(boost::program_options::options_description& desc, bool table = true) {
  namespace po = boost::program_options;
  desc.add_options()("help,h", "this help")
      ("frames", po::value<std::string>()->required(), "folder of recorded frames (meta.json)");
  if (table) desc.add_options()("table", po::value<std::string>()->required(), "colour table (.ctable)");
}

// --ball-radius-mm: the ball's radius for the radius distance and the ball-centre plane
// (vision.ball.radius_mm on the robot). The default is the 2010 ball's (digest §3.1, 28 mm);
// the ball of the B-Human 2009 frames is larger (41.5 mm: tests/vision/README).
inline void addBallRadiusOption(boost::program_options::options_description& desc) {
  namespace po = boost::program_options;
  desc.add_options()("ball-radius-mm", po::value<float>()->default_value(VisionParams{}.ballRadiusMm),
                     "the ball's radius (mm) for its distances");
}

inline VisionParams paramsFrom(const boost::program_options::variables_map& vm) {
  VisionParams p;
  const float r = vm["ball-radius-mm"].as<float>();
  if (!(r >= 1 && r <= 500)) throw std::invalid_argument("--ball-radius-mm: " + std::to_string(r) + " is outside 1..500");
  p.ballRadiusMm = r;
  return p;
}

}  // namespace vision::tools
