#include "SimRig.hpp"

#include <boost/program_options/parsers.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "WorldSetup.hpp"
#include "motion/generator/ActionGenerator.hpp"
#include "motion/generator/ClippedGenerator.hpp"
#include "motion/generator/DistributedGenerator.hpp"
#include "motion/generator/FallGuardGenerator.hpp"
#include "motion/generator/Poses.hpp"
#include "motion/generator/StandGenerator.hpp"
#include "motion/walk/WalkGenerators.hpp"
#include "utils/options.hpp"

#ifndef RUNSWIFT_SOURCE_DIR
#define RUNSWIFT_SOURCE_DIR "."
#endif

namespace motiontools {

namespace po = boost::program_options;
using Body = ActionCommand::Body;

std::string defaultPosDir() { return std::string(RUNSWIFT_SOURCE_DIR) + "/config/pos"; }

namespace {

// The tree the Motion thread runs (DistributedGenerator::makeStandardGenerators) plus the
// walks, built the way the lead's wiring will: STAND, INITIAL, REF_PICKUP, the .pos actions,
// the walks and kicks, behind the fall guard, all wrapped in the ClippedGenerator.
std::unique_ptr<Generator> makeTree(const std::string& posDir, const walk::WalkConfig& wc,
                                    walk::FastWalkGenerator*& fast) {
  auto d = std::make_unique<DistributedGenerator>();
  d->set(Body::STAND, std::make_shared<StandGenerator>(500.0f, 0.5f, 1.0f));
  d->set(Body::INITIAL, std::make_shared<StandGenerator>(1500.0f, 0.15f, 1.0f));
  d->set(Body::REF_PICKUP, std::make_shared<StandGenerator>(500.0f, 0.3f, 0.3f));
  const std::pair<Body::ActionType, const char*> scripts[] = {
      {Body::GETUP_FRONT, "getupFront.pos"}, {Body::GETUP_BACK, "getupBack.pos"},
      {Body::GOALIE_SIT, "goalieSit.pos"}};
  for (const auto& [action, file] : scripts) {
    const std::filesystem::path p = std::filesystem::path(posDir) / file;
    if (std::filesystem::exists(p))
      d->set(action, std::make_shared<ActionGenerator>(file, loadPosFile(p.string())),
             action != Body::GOALIE_SIT);
  }
  for (walk::WalkSlot& s : walk::makeWalkGenerators(wc)) {
    if (s.action == Body::FAST) fast = dynamic_cast<walk::FastWalkGenerator*>(s.generator.get());
    d->set(s.action, std::move(s.generator), s.usesHead);
  }
  // §7.4: falls go limp and trigger the get-ups, as in makeStandardGenerators.
  return std::make_unique<ClippedGenerator>(std::make_unique<FallGuardGenerator>(std::move(d)));
}

}  // namespace

void addRigOptions(po::options_description& desc) {
  desc.add_options()("sim-config", po::value<std::string>(), "the simulator's INI (default config/simulator/spl2010.cfg)")(
      "robot-seed", po::value<unsigned>()->default_value(0),
      "the simulated robot's variation seed (issue 16: mass, motor strength, friction, sensor biases), 0 nominal");
  sim::addSimulatorOptions(desc);
  desc.add_options()("walk-config", po::value<std::string>(),
                     "an INI of walk and kick keys under the command line's ([walk] fast.slipturn=0.877; "
                     "e.g. config/motion/realistic-odometry.cfg)");
}

void readWalkConfigFile(const po::options_description& desc, po::variables_map& vm) {
  if (!vm.count("walk-config")) return;
  const std::string path = vm["walk-config"].as<std::string>();
  for (const options::FileEntry& e : options::parseIniFile(path)) {
    const std::string where = path + ":" + std::to_string(e.line);
    if ((e.key.rfind("walk.", 0) != 0 && e.key.rfind("kick.", 0) != 0) || !desc.find_nothrow(e.key, false))
      throw std::invalid_argument(where + ": '" + e.key + "' is not a walk or kick option (see --help)");
    try {
      // A key given on the command line stays (po::store keeps a value already stored).
      const std::vector<std::string> arg{"--" + e.key + "=" + e.value};
      po::store(po::command_line_parser(arg).options(desc).run(), vm);
    } catch (const po::error& err) {
      throw std::invalid_argument(where + ": " + err.what());
    }
  }
  po::notify(vm);
}

void readRigOptions(const po::variables_map& vm, RigOptions& o) {
  if (vm.count("sim-config")) o.simConfig = vm["sim-config"].as<std::string>();
  o.config = sim::simulatorConfig(vm, sim::loadSimulatorConfig(o.simConfig.empty() ? sim::defaultConfigPath() : o.simConfig));
  if (vm.count("robot-seed")) o.robotSeed = vm["robot-seed"].as<unsigned>();
}

sim::SimConfig rigConfig(const RigOptions& o) {
  sim::SimConfig config =
      o.config ? *o.config : sim::loadSimulatorConfig(o.simConfig.empty() ? sim::defaultConfigPath() : o.simConfig);
  config.sensors.seed = o.seed;
  if (o.sensorNoise) {
    // §6.14's accuracies (the realistic profile has them too).
    config.sensors.accelNoise = std::max(config.sensors.accelNoise, 0.01f);
    config.sensors.gyroNoise = std::max(config.sensors.gyroNoise, 0.05f);
    config.sensors.fsrNoise = std::max(config.sensors.fsrNoise, 0.2f);
  }
  return config;
}

SimRig::SimRig(const RigOptions& o) {
  const sim::SimConfig config = rigConfig(o);
  sim::RobotSetup r;
  r.variationSeed = o.robotSeed;
  r.x = o.x;
  r.y = o.y;
  r.theta = o.theta;
  r.pose.angles = poses::stand();
  r.pose.stiffnesses.fill(1.0f);
  world_ = std::make_unique<sim::SimWorld>(config, std::vector<sim::RobotSetup>{r});
  world_->placeBall(o.ballX, o.ballY);
  tree_ = makeTree(o.posDir.empty() ? defaultPosDir() : o.posDir, o.walk, fast_);
}

SimRig::~SimRig() = default;

void SimRig::tick(const ActionCommand::All& request) {
  Odometry delta;
  const auto t0 = std::chrono::steady_clock::now();
  const JointValues j = tree_->makeJoints(request, world_->sensors(0), delta);
  lastTickNs_ = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count();
  odometry_ += delta;
  track_.add(delta);
  world_->command(0, j);
  world_->step10ms();
  if (onTick_) onTick_();
}

void SimRig::run(const ActionCommand::All& request, double seconds, const std::function<bool()>& until) {
  const long n = std::lround(seconds * 100);
  for (long i = 0; i < n; ++i) {
    tick(request);
    if (until && until()) return;
  }
}

void SimRig::resetOdometry() {
  odometry_ = {};
  track_ = {};
}

sim::ObjectTruth SimRig::truth() const {
  const sim::GroundTruthFrame f = world_->groundTruth();
  return f.objects.at(0);
}

void SimRig::placeBallInRobotFrame(double forwardMm, double leftMm) {
  const sim::ObjectTruth r = truth();
  const double c = std::cos(r.heading), s = std::sin(r.heading);
  world_->placeBall(r.x + forwardMm * c - leftMm * s, r.y + forwardMm * s + leftMm * c);
}

}  // namespace motiontools
