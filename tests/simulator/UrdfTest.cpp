#include <gtest/gtest.h>

#include "RobotXml.hpp"
#include "SimConfig.hpp"
#include "Urdf.hpp"
#include "types/body.hpp"

TEST(Urdf, TheNaoModelHasTheReportsJoints) {
  const sim::UrdfRobot nao = sim::loadUrdf(sim::defaultModelPath());
  for (std::string_view n : body::Joints::names) {
    const sim::UrdfJoint* j = nao.joint(std::string(n));
    ASSERT_NE(j, nullptr) << n;
    EXPECT_EQ(j->type, "revolute") << n;
    // body.hpp's limits were taken from this model; they must agree.
    const auto code = *body::Joints::fromName(n);
    EXPECT_NEAR(j->lower, body::Joints::limits[code].min, 1e-5) << n;
    EXPECT_NEAR(j->upper, body::Joints::limits[code].max, 1e-5) << n;
    EXPECT_NEAR(j->effort, body::Joints::limits[code].maxEffort, 1e-3) << n;
  }
  ASSERT_NE(nao.joint("RHipYawPitch"), nullptr);
  EXPECT_NEAR(nao.totalMass(), 4.84, 0.05);  // the model's README: about 4.84 kg
}

TEST(Urdf, ParsesFramesAndInertials) {
  const sim::UrdfRobot r = sim::parseUrdf(
      "<robot name='t'><link name='a'><inertial><mass value='2'/><origin xyz='0 0 0.1'/>"
      "<inertia ixx='1' iyy='2' izz='3'/></inertial></link><link name='b'/>"
      "<joint name='j' type='revolute'><parent link='a'/><child link='b'/>"
      "<origin xyz='1 2 3' rpy='0 0 1.5707963'/><axis xyz='0 2 0'/>"
      "<limit lower='-1' upper='1' effort='3' velocity='4'/></joint></robot>",
      "inline");
  ASSERT_EQ(r.joints.size(), 1u);
  const sim::UrdfJoint& j = r.joints[0];
  EXPECT_DOUBLE_EQ(j.origin.p[2], 3);
  EXPECT_NEAR(j.origin.R[3], 1, 1e-6);  // yaw 90 degrees: x maps to y
  EXPECT_DOUBLE_EQ(j.axis[1], 1);       // normalised
  EXPECT_DOUBLE_EQ(r.links.at("a").inertial->mass, 2);
  EXPECT_DOUBLE_EQ(r.links.at("a").inertial->origin.p[2], 0.1);
}

// The kinematics tests read the model through this reader too (issue 12): the rpy as written
// and the mimic joint (RHipYawPitch follows LHipYawPitch, §3.2).
TEST(Urdf, KeepsTheWrittenRpyAndTheMimicJoint) {
  const sim::UrdfRobot nao = sim::loadUrdf(sim::defaultModelPath());
  EXPECT_EQ(nao.joint("RHipYawPitch")->mimic, "LHipYawPitch");
  EXPECT_EQ(nao.joint("LHipYawPitch")->mimic, "");
  const sim::UrdfRobot r = sim::parseUrdf(
      "<robot name='t'><link name='a'/><link name='b'/><link name='c'/>"
      "<joint name='j' type='revolute'><parent link='a'/><child link='b'/><origin rpy='0.1 0.2 0.3'/></joint>"
      "<joint name='k' type='revolute'><parent link='b'/><child link='c'/><mimic joint='j'/></joint></robot>",
      "inline");
  EXPECT_DOUBLE_EQ(r.joint("j")->rpy[1], 0.2);
  EXPECT_EQ(r.joint("k")->mimic, "j");
  try {
    sim::parseUrdf("<robot name='t'><link name='a'/><link name='b'/><joint name='k' type='revolute'>"
                   "<parent link='a'/><child link='b'/><mimic joint='nope'/></joint></robot>",
                   "m.urdf");
    ADD_FAILURE() << "a mimic of an unknown joint was accepted";
  } catch (const sim::UrdfError& e) {
    EXPECT_NE(std::string(e.what()).find("m.urdf: joint 'k': mimics unknown joint 'nope'"), std::string::npos) << e.what();
  }
}

TEST(Urdf, BadModelsNameWhatIsWrong) {
  auto error = [](const std::string& xml) {
    try {
      sim::parseUrdf(xml, "model.urdf");
    } catch (const sim::UrdfError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("<robot><link name='a'>").find("model.urdf"), std::string::npos);
  EXPECT_NE(error("<robot><link name='a'/><joint name='j' type='fixed'><parent link='a'/>"
                  "<child link='zz'/></joint></robot>")
                .find("'zz'"),
            std::string::npos);
  EXPECT_NE(error("<robot><link name='a'><inertial><mass value='x'/><inertia ixx='1' iyy='1' izz='1'/>"
                  "</inertial></link></robot>")
                .find("mass"),
            std::string::npos);
  EXPECT_THROW(sim::loadUrdf("/nonexistent.urdf"), sim::UrdfError);
  // A model without the Nao's joints cannot become a simulated Nao.
  const sim::UrdfRobot tiny = sim::parseUrdf("<robot name='x'><link name='torso'/></robot>", "x");
  EXPECT_THROW(sim::robotXml(tiny, 0, sim::Team::Red, sim::SimConfig{}), sim::UrdfError);
}
