// Issue 16: the realistic profile reaches the motion rig (utils/motion's SimRig) through its
// options, and its 40 ms matter: FastWalk on the nominal robot walks slower than on the ideal
// simulator. Loose bounds (variation_bench gives the figures: 32.6 ideal, 26.5 realistic).
#include <gtest/gtest.h>

#include <boost/program_options.hpp>

#include "SimRig.hpp"

namespace po = boost::program_options;

namespace {

// Metres per second of FastWalk at its full step over 3 s, after 1 s of standing and 2 s of
// speeding up; NAN if it fell.
double walkSpeed(const std::vector<std::string>& args) {
  po::options_description desc;
  motiontools::addRigOptions(desc);
  std::vector<const char*> argv = {"test"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  po::variables_map vm;
  po::store(po::parse_command_line(static_cast<int>(argv.size()), argv.data(), desc), vm);
  po::notify(vm);
  motiontools::RigOptions o;
  motiontools::readRigOptions(vm, o);
  motiontools::SimRig rig(o);
  ActionCommand::All stand, walk;
  stand.body.actionType = ActionCommand::Body::STAND;
  walk.body.actionType = ActionCommand::Body::FAST;
  walk.body.forward = static_cast<std::int32_t>(o.walk.fast.maxForwardMm);
  rig.run(stand, 1.0);
  rig.run(walk, 2.0);
  const double x0 = rig.truth().x;
  rig.run(walk, 3.0, [&] { return rig.fallen(); });
  return rig.fallen() ? NAN : (rig.truth().x - x0) / 3.0 / 1000;
}

}  // namespace

TEST(RealisticProfile, TheRigsWalkFeelsTheLatency) {
  const double ideal = walkSpeed({});
  const double realistic = walkSpeed({"--sim.profile", "realistic"});
  const double latencyOnly = walkSpeed({"--latency.command_ms", "20", "--latency.sensor_ms", "10"});
  std::printf("FastWalk forward: ideal %.3f m/s, realistic %.3f m/s, latency only %.3f m/s\n", ideal, realistic,
              latencyOnly);
  ASSERT_TRUE(std::isfinite(ideal) && std::isfinite(realistic) && std::isfinite(latencyOnly)) << "a walk fell";
  EXPECT_GT(ideal, 0.25);
  EXPECT_GT(realistic, 0.15);
  EXPECT_LT(realistic, ideal - 0.02);
  EXPECT_LT(latencyOnly, ideal - 0.02);
}
