// Issue 16 in a running world: the command and sensor latencies through SimDcm (as libagent
// drives it), the DCM's timed commands, the torque-speed curve, robot-to-robot variation from
// a seed, the encoders' steps, the IMU's biases and filter, the FSR offsets, the carpet.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>

#include "SimDcm.hpp"
#include "SimTestWorld.hpp"

namespace J = body::Joints;
namespace S = body::Sensors;

namespace {

// One DCM cycle as Simulation runs it: pre-cycle actuate, step, post-cycle read.
struct DcmLoop {
  sim::SimWorld& world;
  sim::SimDcm dcm;
  rstime::Microseconds now = 1'000'000;
  explicit DcmLoop(sim::SimWorld& w) : world(w), dcm(w, 0) { dcm.setNowUs(now); }
  SensorValues cycle(const JointValues& j, rstime::Microseconds reachInUs = 0) {
    libagent::ActuatorFrame f;
    f.angles = j.angles;
    f.stiffnesses = j.stiffnesses;
    f.atUs = now + reachInUs;
    dcm.actuate(f);
    world.step10ms();
    now += 10'000;
    dcm.setNowUs(now);
    SensorValues s;
    dcm.readSensors(s);
    return s;
  }
};

// How many post-cycles after a step in HeadYaw's command the joint sensor first shows it.
int cyclesUntilTheStepShows(int commandMs, int sensorMs, int* earlyMoves) {
  sim::SimConfig c = simtest::config();
  c.latency.commandMs = commandMs;
  c.latency.sensorMs = sensorMs;
  sim::SimWorld w(c, {simtest::standingAt(0, 0, 0)});
  DcmLoop loop(w);
  JointValues pose = sim::standPose(1.0f);
  SensorValues s{};
  for (int i = 0; i < 100; ++i) s = loop.cycle(pose);
  const float before = s.jointAngles[J::HeadYaw];
  pose.angles[J::HeadYaw] = 0.5f;
  *earlyMoves = 0;
  for (int n = 1; n <= 30; ++n) {
    s = loop.cycle(pose);
    const float moved = std::fabs(s.jointAngles[J::HeadYaw] - before);
    if (moved > 2e-3f) return n;
    if (moved > 2e-4f) ++*earlyMoves;
  }
  return -1;
}

double peakSpeed(sim::SimWorld& w, int joint, float from, float to) {
  const int id = mj_name2id(w.model(), mjOBJ_JOINT, (sim::robotPrefix(0) + std::string(J::names[joint])).c_str());
  const int dof = w.model()->jnt_dofadr[id];
  JointValues pose = sim::standPose(1.0f);
  pose.angles[joint] = from;
  simtest::hold(w, 0, pose, 0.5);
  pose.angles[joint] = to;
  double peak = 0;
  for (int i = 0; i < 60; ++i) {
    w.command(0, pose);
    w.step10ms();
    peak = std::max(peak, std::fabs(w.data()->qvel[dof]));
  }
  return peak;
}

}  // namespace

TEST(Realism, AJointStepShowsAfterTheConfiguredDelaysAndNotBefore) {
  // With no latency a command shows in the very next post-cycle (the 10 ms cycle itself);
  // each 10 ms of command or sensor latency adds one cycle, and nothing moves earlier.
  for (const auto& [cmd, sens] : {std::pair{0, 0}, {20, 10}, {0, 30}, {40, 0}, {20, 20}}) {
    int early = 0;
    EXPECT_EQ(cyclesUntilTheStepShows(cmd, sens, &early), 1 + (cmd + sens) / 10)
        << "command " << cmd << " ms, sensor " << sens << " ms";
    EXPECT_EQ(early, 0) << "command " << cmd << " ms, sensor " << sens << " ms";
  }
}

TEST(Realism, TheDcmsTargetTimeIsHonoured) {
  // A command to be reached 200 ms from now is interpolated to: half-way at 100 ms.
  for (int cmd : {0, 30}) {
    sim::SimConfig c = simtest::config();
    c.latency.commandMs = cmd;
    sim::SimWorld w(c, {simtest::standingAt(0, 0, 0)});
    w.liftRobot(0, 0, 0);
    DcmLoop loop(w);
    JointValues pose = sim::standPose(1.0f);
    for (int i = 0; i < 50; ++i) loop.cycle(pose);
    pose.angles[J::HeadYaw] = 0.4f;
    SensorValues s = loop.cycle(pose, 200'000);
    JointValues keep = pose;  // later frames ask for the same angle at the same time
    for (int i = 1; i < 10 + cmd / 10; ++i) s = loop.cycle(keep, 200'000 - i * 10'000);
    // The target is half-way (0.2 rad); the servo follows a 2 rad/s ramp kd/kp = 20 ms behind.
    EXPECT_NEAR(s.jointAngles[J::HeadYaw], 0.16, 0.03) << "command latency " << cmd;
    for (int i = 0; i < 20; ++i) s = loop.cycle(keep);
    EXPECT_NEAR(s.jointAngles[J::HeadYaw], 0.4, 0.01) << "command latency " << cmd;
  }
}

TEST(Realism, TheTorqueSpeedCurveCapsAFastJoint) {
  // HeadYaw of a robot held in the air, from -1.5 to 1.5 rad, the target not slewed: the
  // ideal servo (stall torque at any speed) spins the light head well past the no-load speed,
  // the DC motor's line does not let it.
  sim::SimConfig c = simtest::config();
  c.motor.targetSlew = false;
  const double noLoad = 8.26797;  // URDF velocity limit of HeadYaw
  double ideal = 0, real = 0;
  {
    sim::SimWorld w(c, {simtest::standingAt(0, 0, 0)});
    w.liftRobot(0, 0, 0);
    ideal = peakSpeed(w, J::HeadYaw, -1.5f, 1.5f);
  }
  c.motor.torqueSpeed = true;
  {
    sim::SimWorld w(c, {simtest::standingAt(0, 0, 0)});
    w.liftRobot(0, 0, 0);
    real = peakSpeed(w, J::HeadYaw, -1.5f, 1.5f);
  }
  std::printf("HeadYaw peak speed: ideal servo %.1f rad/s, torque-speed curve %.2f rad/s (no-load %.2f)\n", ideal,
              real, noLoad);
  EXPECT_GT(ideal, 1.3 * noLoad);
  EXPECT_LT(real, 1.01 * noLoad);
  EXPECT_GT(real, 0.7 * noLoad);  // it still gets near it
}

TEST(Realism, OneSeedIsTheSameRobotTwiceAndTwoSeedsTwoRobots) {
  auto make = [](unsigned seed) {
    sim::SimConfig c = simtest::config();
    c.sensors.gyroBias = 0.01f;
    c.sensors.fsrGain = 0.1f;
    sim::RobotSetup r = simtest::standingAt(0, 0, 0);
    r.variationSeed = seed;
    return std::make_unique<sim::SimWorld>(c, std::vector<sim::RobotSetup>{r});
  };
  auto a = make(5), b = make(5), other = make(6), nominal = make(0);
  EXPECT_EQ(a->robotMass(0), b->robotMass(0));
  EXPECT_EQ(a->variation(0).strength, b->variation(0).strength);
  EXPECT_EQ(a->variation(0).footFriction, b->variation(0).footFriction);
  EXPECT_EQ(a->variation(0).gyroBias, b->variation(0).gyroBias);
  EXPECT_NE(a->robotMass(0), other->robotMass(0));
  EXPECT_NE(a->variation(0).strength, other->variation(0).strength);
  EXPECT_NE(a->variation(0).footFriction, other->variation(0).footFriction);
  EXPECT_NE(a->variation(0).gyroBias, other->variation(0).gyroBias);
  // Within the ranges.
  for (auto* w : {a.get(), other.get()}) {
    EXPECT_NEAR(w->robotMass(0), nominal->robotMass(0), 0.05 * nominal->robotMass(0) + 1e-9);
    for (double s : w->variation(0).strength) EXPECT_NEAR(s, 1.0, 0.1 + 1e-9);
    EXPECT_GE(w->variation(0).footFriction, 0.5);
    EXPECT_LE(w->variation(0).footFriction, 1.0);
  }
  EXPECT_EQ(nominal->variation(0).massScale, 1.0);
  // The same robot behaves the same: a second of standing, bit for bit.
  simtest::hold(*a, 0, sim::standPose(1.0f), 1.0);
  simtest::hold(*b, 0, sim::standPose(1.0f), 1.0);
  simtest::hold(*other, 0, sim::standPose(1.0f), 1.0);
  EXPECT_EQ(a->torsoHeight(0), b->torsoHeight(0));
  EXPECT_EQ(a->sensors(0).sensors[S::LFootFsrFrontLeft], b->sensors(0).sensors[S::LFootFsrFrontLeft]);
  EXPECT_NE(a->torsoHeight(0), other->torsoHeight(0));
}

TEST(Realism, EachRobotOfAWorldGetsItsOwnSeed) {
  sim::SimConfig c = simtest::config();
  c.variation.seeds = "3,4";
  sim::SimWorld w(c, {simtest::standingAt(-1000, 0, 0), simtest::standingAt(1000, 0, M_PI, sim::Team::Blue)});
  EXPECT_EQ(w.variation(0).seed, 3u);
  EXPECT_EQ(w.variation(1).seed, 4u);
  EXPECT_NE(w.robotMass(0), w.robotMass(1));
  // Robot 0 of this world is the robot seed 3 makes alone.
  sim::RobotSetup r = simtest::standingAt(0, 0, 0);
  r.variationSeed = 3;
  sim::SimWorld alone(simtest::config(), {r});
  EXPECT_EQ(alone.robotMass(0), w.robotMass(0));
  EXPECT_EQ(alone.variation(0).strength, w.variation(0).strength);
}

TEST(Realism, JointSensorsReadInEncoderSteps) {
  sim::SimConfig c = simtest::config();
  c.sensors.jointEncoderBits = 12;
  sim::SimWorld w(c, {simtest::standingAt(0, 0, 0)});
  simtest::hold(w, 0, sim::standPose(1.0f), 0.3);
  const double step = 2 * M_PI / 4096;
  int offStep = 0;
  for (std::size_t j = 0; j < J::NUM; ++j) {
    const double k = w.sensors(0).jointAngles[j] / step;
    if (std::fabs(k - std::round(k)) > 1e-3) ++offStep;
  }
  EXPECT_EQ(offStep, 0);
  // The exact model does not read in steps.
  sim::SimWorld exact(simtest::config(), {simtest::standingAt(0, 0, 0)});
  simtest::hold(exact, 0, sim::standPose(1.0f), 0.3);
  int exactOff = 0;
  for (std::size_t j = 0; j < J::NUM; ++j) {
    const double k = exact.sensors(0).jointAngles[j] / step;
    if (std::fabs(k - std::round(k)) > 1e-3) ++exactOff;
  }
  EXPECT_GT(exactOff, 10);
}

TEST(Realism, TheImuHasItsBiasAndItsFilterSettlesOnTheTruth) {
  sim::SimConfig c = simtest::config();
  sim::applyProfile(c, "realistic");
  c.sensors.gyroNoise = c.sensors.accelNoise = 0;  // to see the bias alone
  c.sensors.gyroDrift = 0;
  c.sensors.gyroBias = 0.05f;
  sim::RobotSetup r = simtest::standingAt(0, 0, 0);
  r.variationSeed = 11;
  sim::SimWorld w(c, {r});
  JointValues lean = sim::standPose(1.0f);
  lean.angles[J::LAnklePitch] = lean.angles[J::RAnklePitch] = -0.45f;  // the torso tilts back
  simtest::hold(w, 0, lean, 5.0);
  ASSERT_FALSE(w.fallen(0));
  const SensorValues& s = w.sensors(0);
  EXPECT_NEAR(s.sensors[S::InertialGyrX], w.variation(0).gyroBias[0], 0.005);
  EXPECT_NEAR(s.sensors[S::InertialGyrY], w.variation(0).gyroBias[1], 0.005);
  EXPECT_GT(std::fabs(w.variation(0).gyroBias[0]) + std::fabs(w.variation(0).gyroBias[1]), 0.01);
  // The filter's pitch against the exact one: the gyro bias times the time constant plus the
  // accelerometer bias' tilt, a few hundredths of a radian at most.
  sim::SimConfig e = simtest::config();
  sim::SimWorld exact(e, {simtest::standingAt(0, 0, 0)});
  simtest::hold(exact, 0, lean, 5.0);
  const double truth = exact.sensors(0).sensors[S::InertialAngleY];
  EXPECT_GT(std::fabs(truth), 0.05);  // it does lean
  EXPECT_NEAR(s.sensors[S::InertialAngleY], truth, 0.08);
}

TEST(Realism, AnUnloadedFsrReadsItsOffset) {
  sim::SimConfig c = simtest::config();
  c.sensors.fsrOffset = 0.1f;
  sim::RobotSetup r = simtest::standingAt(0, 0, 0);
  r.variationSeed = 2;
  sim::SimWorld w(c, {r});
  w.liftRobot(0, 0, 0);
  simtest::hold(w, 0, sim::standPose(1.0f), 0.3);
  int pads = 0;
  for (int k = 0; k < 8; ++k) {
    const double off = w.variation(0).fsrOffset[static_cast<std::size_t>(k)];
    EXPECT_NEAR(w.sensors(0).sensors[S::LFootFsrFrontLeft + k], std::max(0.0, off), 1e-6) << k;
    pads += off > 0.01;
  }
  EXPECT_GT(pads, 0);
}

TEST(Realism, TheCarpetsFrictionAndSoftnessAreOptions) {
  sim::SimConfig c = simtest::config();
  c.contact.carpetFriction = 0.7f;
  c.contact.timeConstant = 0.03f;
  c.contact.dampingRatio = 0.8f;
  sim::SimWorld w(c, {simtest::standingAt(0, 0, 0)});
  const int carpet = mj_name2id(w.model(), mjOBJ_GEOM, "carpet");
  const int foot = mj_name2id(w.model(), mjOBJ_GEOM, (sim::robotPrefix(0) + "LFoot").c_str());
  EXPECT_FLOAT_EQ(static_cast<float>(w.model()->geom_friction[3 * carpet]), 0.7f);
  EXPECT_FLOAT_EQ(static_cast<float>(w.model()->geom_solref[mjNREF * carpet]), 0.03f);
  EXPECT_FLOAT_EQ(static_cast<float>(w.model()->geom_solref[mjNREF * foot + 1]), 0.8f);
  // A softer carpet lets the robot sink further into it.
  simtest::hold(w, 0, sim::standPose(1.0f), 1.0);
  sim::SimWorld hard(simtest::config(), {simtest::standingAt(0, 0, 0)});
  simtest::hold(hard, 0, sim::standPose(1.0f), 1.0);
  EXPECT_LT(w.torsoHeight(0), hard.torsoHeight(0));
}
