#include <gtest/gtest.h>

#include <boost/program_options.hpp>
#include <cmath>

#include "ConfigFile.hpp"
#include "FieldXml.hpp"
#include "SimConfig.hpp"
#include "types/FieldGeometry.hpp"
#include "WorldSetup.hpp"
#include "../support/ErrorText.hpp"

using simtest::configError;
using simtest::writeConfigFile;

TEST(SimConfig, DefaultsAreThe2010Field) {
  const sim::FieldGeometry f;
  EXPECT_EQ(f.length, 6050);
  EXPECT_EQ(f.width, 4050);
  EXPECT_EQ(f.lineWidth, 50);
  EXPECT_EQ(f.centreCircleDiameter, 1250);
  EXPECT_EQ(f.goalBoxLength, 650);
  EXPECT_EQ(f.goalBoxWidth, 2250);
  EXPECT_EQ(f.penaltyCrossX, 1200);
  EXPECT_EQ(f.goalWidth, 1400);
  EXPECT_EQ(f.goalPostDiameter, 100);
  EXPECT_EQ(f.goalPostHeight, 800);
  EXPECT_FLOAT_EQ(f.goalPostX(), 2975);  // GOAL_POST_ABS_X_DIST = FIELD_LENGTH/2 - 50
  EXPECT_EQ(sim::BallConfig{}.radius, 28);
  EXPECT_EQ(sim::CameraConfig{}.width, 640);
  // PIXEL_SIZE 0.00126536 at focal length 1: f = 790.3 px.
  const float focal = 320 / std::tan(sim::CameraConfig{}.hfovDeg * 3.14159265f / 360);
  EXPECT_NEAR(focal, 1 / 0.00126536f, 0.1f);
}

TEST(SimConfig, TheShippedFileDescribesThe2010Field) {
  const sim::SimConfig c = sim::loadSimulatorConfig(sim::defaultConfigPath());
  const sim::FieldGeometry d;
  EXPECT_EQ(c.field.length, d.length);
  EXPECT_EQ(c.field.width, d.width);
  EXPECT_EQ(c.field.goalWidth, d.goalWidth);
  EXPECT_EQ(c.field.centreCircleDiameter, d.centreCircleDiameter);
  EXPECT_EQ(c.ball.radius, 28);
  EXPECT_EQ(c.ball.mass, 55);
  EXPECT_EQ(c.physics.substeps, 5);
  EXPECT_NE(c.robot.urdf.find("nao_v32.urdf"), std::string::npos);
}

TEST(SimConfig, FileValuesOverrideDefaultsAndKeepTheRest) {
  const std::string path = writeConfigFile("[field]\nlength = 9050\n[ball]\nradius=32.5\n[colours]\nball = 1 0 0 1\n");
  const sim::SimConfig c = sim::loadSimulatorConfig(path);
  std::remove(path.c_str());
  EXPECT_EQ(c.field.length, 9050);
  EXPECT_EQ(c.field.width, 4050);
  EXPECT_FLOAT_EQ(c.ball.radius, 32.5f);
  EXPECT_EQ(c.colours.ball[1], 0);
}

TEST(SimConfig, ErrorsNameFileLineAndKey) {
  std::string e = configError("[field]\nlength = 6050\nlenght = 6000\n");
  EXPECT_NE(e.find(":3:"), std::string::npos) << e;
  EXPECT_NE(e.find("field.lenght"), std::string::npos) << e;

  testsupport::expectMentions(configError("[ball]\nradius = big\n"), {":2:", "ball.radius"});

  testsupport::expectMentions(configError("[colours]\nball = 1 0.5\n"), {"colours.ball"});

  testsupport::expectMentions(configError("[field]\ngoal_box_width = 5000\n"), {"field.goal_box_width"});

  testsupport::expectMentions(configError("[camera]\nwidth = 641\n"), {"camera.width"});

  testsupport::expectMentions(configError("no equals sign here\n"), {":1:"});

  EXPECT_THROW(sim::loadSimulatorConfig("/nonexistent/sim.cfg"), sim::ConfigError);
}

TEST(SimConfig, CommandLineOverridesOnlyWhatItSets) {
  namespace po = boost::program_options;
  po::options_description desc;
  sim::addSimulatorOptions(desc);
  const char* argv[] = {"prog", "--field.width", "5000", "--colours.carpet", "0 1 0 1"};
  po::variables_map vm;
  po::store(po::parse_command_line(5, argv, desc), vm);
  po::notify(vm);
  sim::SimConfig base;
  base.field.length = 7000;
  const sim::SimConfig c = sim::simulatorConfig(vm, base);
  EXPECT_EQ(c.field.width, 5000);
  EXPECT_EQ(c.field.length, 7000);
  EXPECT_EQ(c.colours.carpet[1], 1);
  EXPECT_EQ(sim::simulatorConfig(vm).field.length, 6050);
}

// The simulated field is the one runswift's perception assumes (robot/types/FieldGeometry.hpp),
// except the carpet beside the side lines: the world has the rules' 675 mm where the 2010 code
// (and FieldGeometry.hpp) has rUNSWift's lab's 80 mm.
TEST(SimConfig, TheWorldIsTheFieldRunswiftExpects) {
  const sim::FieldGeometry f = sim::loadSimulatorConfig(sim::defaultConfigPath()).field;
  EXPECT_EQ(f.lineWidth, field::LINE_WIDTH);
  EXPECT_EQ(f.length, field::LENGTH);
  EXPECT_EQ(f.width, field::WIDTH);
  EXPECT_EQ(f.borderLength, field::LENGTH_OFFSET);
  EXPECT_EQ(f.goalBoxLength, field::GOAL_BOX_LENGTH);
  EXPECT_EQ(f.goalBoxWidth, field::GOAL_BOX_WIDTH);
  EXPECT_EQ(f.penaltyCrossX, field::MARKER_CENTER_X);
  EXPECT_EQ(f.penaltyCrossSize, field::MARKER_SIZE);
  EXPECT_EQ(f.centreCircleDiameter, field::CENTER_CIRCLE_DIAMETER);
  EXPECT_EQ(f.goalPostHeight, field::GOAL_POST_HEIGHT);
  EXPECT_EQ(f.goalBarDiameter, field::GOAL_BAR_DIAMETER);
  EXPECT_EQ(f.goalSupport, field::GOAL_SUPPORT_SIZE);
  EXPECT_EQ(sim::loadSimulatorConfig(sim::defaultConfigPath()).ball.radius, field::BALL_RADIUS);
  for (const auto& p : field::goalPosts()) {
    const sim::GoalPost g = sim::goalPost(f, p.x > 0, p.y > 0);
    EXPECT_NEAR(g.x * 1000, p.x, 1e-3);
    EXPECT_NEAR(g.y * 1000, p.y, 1e-3);
    EXPECT_NEAR(g.radius * 2000, field::GOAL_POST_DIAMETER, 1e-3);
  }
}
