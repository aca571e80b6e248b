// The `kinematics` command-line tool: its JSON, its IK, its errors and exit codes.
#include <gtest/gtest.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace pt = boost::property_tree;

namespace {

struct ToolRun {
  int status = -1;
  std::string out;
};

ToolRun run(const std::string& args) {
  ToolRun r;
  const std::string cmd = std::string(KINEMATICS_TOOL) + " " + args + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int s = pclose(p);
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  return r;
}

pt::ptree json(const std::string& text) {
  pt::ptree t;
  std::istringstream in(text);
  pt::read_json(in, t);
  return t;
}

// Numbers are read from the tree's text: boost's get<double> trips GCC's maybe-uninitialized
// warning under ASan (-Werror).
double value(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  EXPECT_TRUE(!text.empty() && !*end) << "'" << text << "' is not a number";
  return v;
}
double dbl(const pt::ptree& t, const std::string& path) { return value(t.get<std::string>(path)); }

std::vector<double> numbers(const pt::ptree& array) {
  std::vector<double> v;
  for (const auto& [k, c] : array) v.push_back(value(c.data()));
  return v;
}

}  // namespace

TEST(KinematicsTool, ForwardKinematicsAtZero) {
  const ToolRun r = run("fk");
  ASSERT_EQ(r.status, 0);
  const pt::ptree t = json(r.out);
  const auto sole = numbers(t.get_child("torso_frame.left_sole.position_mm"));
  ASSERT_EQ(sole.size(), 3u);
  EXPECT_NEAR(sole[0], 0, 1e-3);
  EXPECT_NEAR(sole[1], 50, 1e-3);
  EXPECT_NEAR(sole[2], -333.01, 1e-3);
  const auto cam = numbers(t.get_child("torso_frame.bottom_camera.position_mm"));
  EXPECT_NEAR(cam[0], 48.8, 1e-3);
  EXPECT_NEAR(cam[2], 150.31, 1e-3);
  EXPECT_NEAR(dbl(t, "robot_relative.bottom_camera.height_mm"), 483.32, 1e-3);
  EXPECT_NEAR(dbl(t, "mass_kg"), 4.836, 1e-3);
  // Camera relative to the sole: 333.01 + 150.31 up.
  const auto fromSole = numbers(t.get_child("camera_from_sole.right_sole.bottom_camera.position_mm"));
  EXPECT_NEAR(fromSole[2], 483.32, 1e-3);
  EXPECT_NEAR(fromSole[1], 50, 1e-3);
}

// The sole pose fk prints, fed to ik, gives the joint angles back.
TEST(KinematicsTool, FkThenIkRoundTrip) {
  const ToolRun fk = run("fk LHipYawPitch=-0.2 LHipRoll=0.1 LHipPitch=-0.6 LKneePitch=1.1 LAnklePitch=-0.4 LAnkleRoll=-0.05");
  ASSERT_EQ(fk.status, 0);
  const pt::ptree t = json(fk.out);
  const auto p = numbers(t.get_child("torso_frame.left_sole.position_mm"));
  const auto rpy = numbers(t.get_child("torso_frame.left_sole.rpy_rad"));
  char arg[256];
  std::snprintf(arg, sizeof arg, "ik --left %.6f,%.6f,%.6f,%.9f,%.9f,%.9f", p[0], p[1], p[2], rpy[0], rpy[1], rpy[2]);
  const ToolRun ik = run(arg);
  ASSERT_EQ(ik.status, 0) << ik.out;
  const pt::ptree s = json(ik.out);
  EXPECT_EQ(s.get<std::string>("left.status"), "ok");
  const pt::ptree& first = s.get_child("left.solutions").begin()->second;
  EXPECT_NEAR(dbl(first, "joints_rad.LHipYawPitch"), -0.2, 1e-4);
  EXPECT_NEAR(dbl(first, "joints_rad.LHipRoll"), 0.1, 1e-4);
  EXPECT_NEAR(dbl(first, "joints_rad.LHipPitch"), -0.6, 1e-4);
  EXPECT_NEAR(dbl(first, "joints_rad.LKneePitch"), 1.1, 1e-4);
  EXPECT_NEAR(dbl(first, "joints_rad.LAnklePitch"), -0.4, 1e-4);
  EXPECT_NEAR(dbl(first, "joints_rad.LAnkleRoll"), -0.05, 1e-4);
  EXPECT_LT(dbl(first, "position_error_mm"), 1e-3);
}

TEST(KinematicsTool, BothFeetShareTheHipYawPitch) {
  const ToolRun r = run("ik --left 10,55,-290,0,0,0.15 --right=-10,-55,-290,0,0,-0.15");
  ASSERT_EQ(r.status, 0) << r.out;
  const pt::ptree t = json(r.out);
  EXPECT_EQ(t.get<std::string>("shared_hip_yaw_pitch.status"), "ok");
  const double hyp = dbl(t, "shared_hip_yaw_pitch.hip_yaw_pitch_rad");
  EXPECT_LT(hyp, 0);  // toes out
  const pt::ptree& l = t.get_child("shared_hip_yaw_pitch.left.solutions").begin()->second;
  const pt::ptree& rr = t.get_child("shared_hip_yaw_pitch.right.solutions").begin()->second;
  EXPECT_DOUBLE_EQ(dbl(l, "joints_rad.LHipYawPitch"), hyp);
  EXPECT_DOUBLE_EQ(dbl(rr, "joints_rad.RHipYawPitch"), hyp);
}

TEST(KinematicsTool, UnreachableAndBadInputAreReported) {
  const ToolRun far = run("ik --left 0,50,-420,0,0,0");
  EXPECT_EQ(far.status, 3);
  EXPECT_EQ(json(far.out).get<std::string>("left.status"), "too far");
  EXPECT_EQ(run("fk NoSuchJoint=1").status, 2);
  EXPECT_EQ(run("fk HeadYaw=fast").status, 2);
  EXPECT_EQ(run("fk --support middle").status, 2);
  EXPECT_EQ(run("fk LHipYawPitch=0.1 RHipYawPitch=0.2").status, 2);
  EXPECT_EQ(run("fk --kinematics.cameraoffsetYtop=90").status, 2);
  EXPECT_EQ(run("ik --left 1,2,3").status, 2);
  EXPECT_EQ(run("dance").status, 2);
  EXPECT_EQ(run("").status, 2);
}

TEST(KinematicsTool, CalibrationOptionsApply) {
  const ToolRun a = run("fk HeadPitch=0.2"), b = run("fk HeadPitch=0.2 --kinematics.cameraoffsetYbottom=2");
  ASSERT_EQ(a.status, 0);
  ASSERT_EQ(b.status, 0);
  const double pa = dbl(json(a.out), "robot_relative.bottom_camera.pitch_rad");
  const double pb = dbl(json(b.out), "robot_relative.bottom_camera.pitch_rad");
  EXPECT_NEAR(pb - pa, 2 * 3.14159265 / 180, 1e-5);
}
