// Issue 16's pieces without a world: the profile and its options, the errors that name a bad
// setting, the DC motor's torque-speed line, the gears' dead band, the encoder's steps and
// the FSR calibration.
#include <gtest/gtest.h>

#include <boost/program_options.hpp>
#include <cmath>

#include "FootSensors.hpp"
#include "MotorModel.hpp"
#include "ConfigFile.hpp"
#include "SimConfig.hpp"
#include "../support/ErrorText.hpp"

namespace po = boost::program_options;

namespace {

using simtest::configError;
using simtest::writeConfigFile;

sim::SimConfig fromCommandLine(std::vector<std::string> args) {
  po::options_description desc;
  sim::addSimulatorOptions(desc);
  po::variables_map vm;
  args.insert(args.begin(), "test");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  po::store(po::parse_command_line(static_cast<int>(argv.size()), argv.data(), desc), vm);
  po::notify(vm);
  return sim::simulatorConfig(vm);
}

}  // namespace

TEST(Realism, TheIdealProfileIsTheDefault) {
  const sim::SimConfig c;
  EXPECT_EQ(c.profile, "ideal");
  EXPECT_EQ(c.latency.commandMs, 0);
  EXPECT_EQ(c.latency.sensorMs, 0);
  EXPECT_FALSE(c.motor.torqueSpeed);
  EXPECT_EQ(c.motor.backlash, 0);
  EXPECT_TRUE(c.motor.targetSlew);
  EXPECT_EQ(c.sensors.jointEncoderBits, 0);
  EXPECT_FALSE(c.sensors.angleFromFilter);
  EXPECT_EQ(c.variation.seed, 0u);
  EXPECT_FLOAT_EQ(c.contact.carpetFriction, 0.5f);  // what FieldXml's carpet always had
  // Going realistic and back to ideal gives the defaults again (the sensor seed is kept).
  sim::SimConfig d;
  d.sensors.seed = 7;
  sim::applyProfile(d, "realistic");
  EXPECT_EQ(d.latency.commandMs + d.latency.sensorMs + 10, 40);  // 40 ms from command to its reading
  EXPECT_TRUE(d.motor.torqueSpeed);
  EXPECT_EQ(d.sensors.jointEncoderBits, 12);
  EXPECT_TRUE(d.sensors.angleFromFilter);
  sim::applyProfile(d, "ideal");
  EXPECT_EQ(d.latency.commandMs, 0);
  EXPECT_FALSE(d.motor.torqueSpeed);
  EXPECT_EQ(d.sensors.jointEncoderBits, 0);
  EXPECT_EQ(d.sensors.accelNoise, 0);
  EXPECT_EQ(d.sensors.seed, 7u);
}

TEST(Realism, SettingsAfterTheProfileOverrideIt) {
  // In a file the profile applies first wherever it stands.
  const std::string path = writeConfigFile("[latency]\ncommand_ms = 40\n[sim]\nprofile = realistic\n");
  const sim::SimConfig f = sim::loadSimulatorConfig(path);
  std::remove(path.c_str());
  EXPECT_EQ(f.profile, "realistic");
  EXPECT_EQ(f.latency.commandMs, 40);
  EXPECT_EQ(f.latency.sensorMs, 10);
  // On the command line likewise.
  const sim::SimConfig c = fromCommandLine({"--latency.sensor_ms", "0", "--sim.profile", "realistic"});
  EXPECT_EQ(c.latency.commandMs, 20);
  EXPECT_EQ(c.latency.sensorMs, 0);
  EXPECT_TRUE(c.motor.torqueSpeed);
  const sim::SimConfig ideal = fromCommandLine({});
  EXPECT_EQ(ideal.latency.commandMs, 0);
}

TEST(Realism, BadSettingsAreNamed) {
  std::string path;
  std::string e = configError("[latency]\ncommand_ms = 15\n", &path);
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("latency.command_ms"), std::string::npos) << e;
  EXPECT_NE(e.find("multiple of 10"), std::string::npos) << e;
  testsupport::expectMentions(configError("[latency]\nsensor_ms = -10\n"), {"latency.sensor_ms"});
  e = configError("# a comment\n[sim]\nprofile = lifelike\n", &path);  // sets path before it is looked for
  testsupport::expectMentions(e, {path + ":3", "sim.profile", "lifelike"});
  testsupport::expectMentions(configError("[variation]\nseeds = 3,x,5\n"), {"variation.seeds", "'x'"});
  testsupport::expectMentions(configError("[sensors]\njoint_encoder_bits = 2\n"), {"sensors.joint_encoder_bits"});
  testsupport::expectMentions(configError("[motor]\ngear_friction = 1.5\n"), {"motor.gear_friction"});
  testsupport::expectMentions(configError("[contact]\ntime_constant = 0.001\n"), {"contact.time_constant"});
  testsupport::expectMentions(configError("[variation]\nfriction_min = 0.9\nfriction_max = 0.6\n"), {"variation.friction_min"});
  testsupport::expectMentions(configError("[motor]\nstall_torque_factor = 0.5\n"), {"motor.stall_torque_factor"});
  testsupport::expectMentions(configError("[contact]\ncarpet_friction = 0\n"), {"contact.carpet_friction"});
  try {
    fromCommandLine({"--sim.profile", "real"});
    ADD_FAILURE() << "--sim.profile real was accepted";
  } catch (const sim::ConfigError& err) {
    EXPECT_NE(std::string(err.what()).find("--sim.profile"), std::string::npos) << err.what();
  }
}

TEST(Realism, VariationSeedsPerRobot) {
  sim::VariationConfig v;
  EXPECT_EQ(sim::variationSeed(v, 0), 0u);  // nominal
  v.seed = 10;
  EXPECT_EQ(sim::variationSeed(v, 0), 10u);
  EXPECT_EQ(sim::variationSeed(v, 3), 13u);
  v.seeds = "4,0,9";
  EXPECT_EQ(sim::variationSeed(v, 0), 4u);
  EXPECT_EQ(sim::variationSeed(v, 1), 0u);
  EXPECT_EQ(sim::variationSeed(v, 2), 9u);
  EXPECT_EQ(sim::variationSeed(v, 3), 13u);  // past the list: seed + index
  v.seeds = "4,,9";
  EXPECT_THROW(sim::variationSeed(v, 2), sim::ConfigError);
}

TEST(Realism, TorqueFallsLinearlyToZeroAtTheNoLoadSpeed) {
  const double stall = 3.0, w0 = 4.0;
  sim::TorqueRange t = sim::torqueSpeedRange(stall, stall, 0, w0);
  EXPECT_DOUBLE_EQ(t.upper, stall);
  EXPECT_DOUBLE_EQ(t.lower, -stall);
  t = sim::torqueSpeedRange(stall, stall, w0 / 2, w0);
  EXPECT_DOUBLE_EQ(t.upper, stall / 2);  // driving: half the torque at half the speed
  EXPECT_DOUBLE_EQ(t.lower, -stall);     // braking: the current limit
  t = sim::torqueSpeedRange(stall, stall, w0, w0);
  EXPECT_NEAR(t.upper, 0, 1e-12);
  t = sim::torqueSpeedRange(stall, stall, -w0 / 4, w0);
  EXPECT_DOUBLE_EQ(t.lower, -0.75 * stall);
  EXPECT_DOUBLE_EQ(t.upper, stall);
  // Stiffness 0.5 halves the current limit, not the voltage line.
  t = sim::torqueSpeedRange(stall / 2, stall, w0 * 0.75, w0);
  EXPECT_DOUBLE_EQ(t.upper, 0.25 * stall);
  t = sim::torqueSpeedRange(stall / 2, stall, w0 * 0.25, w0);
  EXPECT_DOUBLE_EQ(t.upper, stall / 2);
  // Far beyond the no-load speed the motor only brakes.
  t = sim::torqueSpeedRange(stall, stall, 3 * w0, w0);
  EXPECT_LE(t.upper, 0);
  EXPECT_LE(t.lower, t.upper);
}

TEST(Realism, BacklashIsADeadBand) {
  EXPECT_EQ(sim::deadBand(0.004, 0.01), 0);
  EXPECT_EQ(sim::deadBand(-0.004, 0.01), 0);
  EXPECT_NEAR(sim::deadBand(0.02, 0.01), 0.015, 1e-12);
  EXPECT_NEAR(sim::deadBand(-0.02, 0.01), -0.015, 1e-12);
  EXPECT_EQ(sim::deadBand(0.02, 0), 0.02);
}

TEST(Realism, EncodersQuantiseInTwelveBitSteps) {
  const double step = 2 * M_PI / 4096;  // the V3's 12-bit magnetic encoders
  EXPECT_EQ(sim::quantiseAngle(0.3 * step, 12), 0);
  EXPECT_NEAR(sim::quantiseAngle(0.6 * step, 12), step, 1e-15);
  EXPECT_NEAR(sim::quantiseAngle(-2.4 * step, 12), -2 * step, 1e-15);
  EXPECT_NEAR(sim::quantiseAngle(1.0, 12), std::round(1.0 / step) * step, 1e-15);
  EXPECT_EQ(sim::quantiseAngle(0.123456, 0), 0.123456);  // 0 bits: exact
}

TEST(Realism, FsrPadsHaveGainAndOffset) {
  EXPECT_DOUBLE_EQ(sim::fsrReading(1.0, 1.0, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(sim::fsrReading(1.0, 1.2, 0.05), 1.25);
  EXPECT_DOUBLE_EQ(sim::fsrReading(0.0, 1.2, 0.05), 0.05);  // an unloaded pad reads its offset
  EXPECT_EQ(sim::fsrReading(0.0, 1.0, -0.05), 0);           // never below zero
}
