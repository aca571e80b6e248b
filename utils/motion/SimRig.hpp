// One simulated Nao driven by runswift's own generator tree, in process and in lockstep:
// each 10 ms cycle the tree turns the simulator's SensorValues and an ActionCommand into
// JointValues, the simulator steps, and the ground truth is there to compare with.
// This is the development and measuring rig of the motion scenarios (utils/motion).
#pragma once

#include <boost/program_options/options_description.hpp>
#include <boost/program_options/variables_map.hpp>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "SimWorld.hpp"
#include "motion/generator/Generator.hpp"
#include "motion/sensors/FallDetector.hpp"
#include "motion/walk/FastWalkGenerator.hpp"
#include "motion/walk/WalkConfig.hpp"

namespace motiontools {

struct RigOptions {
  std::string simConfig;  // INI; empty: config/simulator/spl2010.cfg
  // The whole simulator config (issue 16: the profile, latencies, motor and sensor models);
  // when set, used instead of loading simConfig.
  std::optional<sim::SimConfig> config;
  unsigned robotSeed = 0;  // the robot's variation seed (issue 16), 0: the config's (nominal)
  std::string posDir;     // .pos scripts; empty: config/pos of the source tree
  unsigned seed = 1;      // sensor noise seed
  bool sensorNoise = true;  // §6.14 accuracies: accelerometer 1%, gyro 5%, FSR 20%
  double x = -2600, y = 0, theta = 0;  // mm, rad: where the robot starts (own half, facing +x:
                                       // 5 m of carpet ahead before the goal)
  double ballX = 3500, ballY = 2500;  // mm: a corner of the carpet, out of the way
  walk::WalkConfig walk;
};

// The simulator's options for the motion tools (issue 16): --sim-config FILE, --robot-seed N
// and every SimConfig key (--sim.profile realistic, --latency.command_ms 40, ...).
void addRigOptions(boost::program_options::options_description& desc);
// --walk-config FILE: its walk.* and kick.* keys into vm where the command line did not set
// them (std::invalid_argument naming the file and line of a bad key or value).
void readWalkConfigFile(const boost::program_options::options_description& desc,
                        boost::program_options::variables_map& vm);
// o.config and o.robotSeed from those options (the file, then the keys given over it).
void readRigOptions(const boost::program_options::variables_map& vm, RigOptions& o);
// The config a rig with these options simulates (o.config, else the file), with o.seed and
// o.sensorNoise applied.
sim::SimConfig rigConfig(const RigOptions& o);

// The source tree's config/pos, where getupFront.pos etc. live.
std::string defaultPosDir();

// Robot-relative stepping of the accumulated odometry: each tick's delta is rotated into
// the field frame at the heading so far, so it compares with the ground truth's track.
struct OdometryTrack {
  double x = 0, y = 0, theta = 0;
  void add(const Odometry& delta) {
    x += delta.forward * std::cos(theta) - delta.left * std::sin(theta);
    y += delta.forward * std::sin(theta) + delta.left * std::cos(theta);
    theta += delta.turn;
  }
};

// A body request as behaviour would send it: forward and left in mm per step (rounded), turn in
// rad per step, the kick's power. One for the scenarios, the benches and the trials.
inline ActionCommand::All bodyRequest(ActionCommand::Body::ActionType a, double forward = 0, double left = 0,
                                      double turn = 0, double power = 1) {
  ActionCommand::All r;
  r.body.actionType = a;
  r.body.forward = static_cast<std::int32_t>(std::lround(forward));
  r.body.left = static_cast<std::int32_t>(std::lround(left));
  r.body.turn = static_cast<float>(turn);
  r.body.power = static_cast<float>(power);
  return r;
}

class SimRig {
 public:
  explicit SimRig(const RigOptions& options);
  ~SimRig();

  // One cycle: sensors -> generator tree -> command -> physics.
  void tick(const ActionCommand::All& request);
  // Ticks `seconds` of simulated time with `request`; stops early if `until` returns true.
  void run(const ActionCommand::All& request, double seconds,
           const std::function<bool()>& until = {});

  sim::SimWorld& world() { return *world_; }
  const SensorValues& sensors() const { return world_->sensors(0); }
  sim::ObjectTruth truth() const;  // robot 0
  // Puts the ball `forwardMm` ahead of and `leftMm` left of robot 0 as it stands now (its
  // frame, Appendix A), where a kick expects it.
  void placeBallInRobotFrame(double forwardMm, double leftMm);
  bool fallen() const { return world_->fallen(0); }
  double seconds() const { return world_->timeUs() / 1e6; }

  Generator& tree() { return *tree_; }
  walk::FastWalkGenerator& fastWalk() { return *fast_; }
  const Odometry& odometry() const { return odometry_; }
  // The odometry integrated into a track (field frame, starting at the origin, heading 0).
  const OdometryTrack& track() const { return track_; }
  void resetOdometry();
  // The last tick's generator compute time (the tree only, not the physics), ns.
  long lastTickNs() const { return lastTickNs_; }
  // Called after every tick (recorders).
  void onTick(std::function<void()> f) { onTick_ = std::move(f); }

 private:
  std::unique_ptr<sim::SimWorld> world_;
  std::unique_ptr<Generator> tree_;
  walk::FastWalkGenerator* fast_ = nullptr;
  Odometry odometry_;
  OdometryTrack track_;
  long lastTickNs_ = 0;
  std::function<void()> onTick_;
};

}  // namespace motiontools
