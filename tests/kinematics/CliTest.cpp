// The `kinematics` command-line tool: its JSON, its IK, its errors and exit codes.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "KinematicsJson.hpp"

using Json = nlohmann::json;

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

Json json(const std::string& text) { return Json::parse(text); }

// The value at a dotted path ("torso_frame.left_sole.position_mm"); a missing key fails the test.
const Json& at(const Json& t, const std::string& path) {
  const Json* j = &t;
  for (std::size_t from = 0; from <= path.size();) {
    const std::size_t dot = std::min(path.find('.', from), path.size());
    j = &j->at(path.substr(from, dot - from));
    from = dot + 1;
  }
  return *j;
}
double dbl(const Json& t, const std::string& path) { return at(t, path).get<double>(); }
std::string str(const Json& t, const std::string& path) { return at(t, path).get<std::string>(); }
std::vector<double> numbers(const Json& array) { return array.get<std::vector<double>>(); }

}  // namespace

TEST(KinematicsTool, ForwardKinematicsAtZero) {
  const ToolRun r = run("fk");
  ASSERT_EQ(r.status, 0);
  const Json t = json(r.out);
  const auto sole = numbers(at(t, "torso_frame.left_sole.position_mm"));
  ASSERT_EQ(sole.size(), 3u);
  EXPECT_NEAR(sole[0], 0, 1e-3);
  EXPECT_NEAR(sole[1], 50, 1e-3);
  EXPECT_NEAR(sole[2], -333.01, 1e-3);
  const auto cam = numbers(at(t, "torso_frame.bottom_camera.position_mm"));
  EXPECT_NEAR(cam[0], 48.8, 1e-3);
  EXPECT_NEAR(cam[2], 150.31, 1e-3);
  EXPECT_NEAR(dbl(t, "robot_relative.bottom_camera.height_mm"), 483.32, 1e-3);
  EXPECT_NEAR(dbl(t, "mass_kg"), 4.836, 1e-3);
  // Camera relative to the sole: 333.01 + 150.31 up.
  const auto fromSole = numbers(at(t, "camera_from_sole.right_sole.bottom_camera.position_mm"));
  EXPECT_NEAR(fromSole[2], 483.32, 1e-3);
  EXPECT_NEAR(fromSole[1], 50, 1e-3);
}

// The sole pose fk prints, fed to ik, gives the joint angles back.
TEST(KinematicsTool, FkThenIkRoundTrip) {
  const ToolRun fk = run("fk LHipYawPitch=-0.2 LHipRoll=0.1 LHipPitch=-0.6 LKneePitch=1.1 LAnklePitch=-0.4 LAnkleRoll=-0.05");
  ASSERT_EQ(fk.status, 0);
  const Json t = json(fk.out);
  const auto p = numbers(at(t, "torso_frame.left_sole.position_mm"));
  const auto rpy = numbers(at(t, "torso_frame.left_sole.rpy_rad"));
  char arg[256];
  std::snprintf(arg, sizeof arg, "ik --left %.6f,%.6f,%.6f,%.9f,%.9f,%.9f", p[0], p[1], p[2], rpy[0], rpy[1], rpy[2]);
  const ToolRun ik = run(arg);
  ASSERT_EQ(ik.status, 0) << ik.out;
  const Json s = json(ik.out);
  EXPECT_EQ(str(s, "left.status"), "ok");
  const Json& first = at(s, "left.solutions").at(0);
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
  const Json t = json(r.out);
  EXPECT_EQ(str(t, "shared_hip_yaw_pitch.status"), "ok");
  const double hyp = dbl(t, "shared_hip_yaw_pitch.hip_yaw_pitch_rad");
  EXPECT_LT(hyp, 0);  // toes out
  const Json& l = at(t, "shared_hip_yaw_pitch.left.solutions").at(0);
  const Json& rr = at(t, "shared_hip_yaw_pitch.right.solutions").at(0);
  EXPECT_DOUBLE_EQ(dbl(l, "joints_rad.LHipYawPitch"), hyp);
  EXPECT_DOUBLE_EQ(dbl(rr, "joints_rad.RHipYawPitch"), hyp);
}

TEST(KinematicsTool, UnreachableAndBadInputAreReported) {
  const ToolRun far = run("ik --left 0,50,-420,0,0,0");
  EXPECT_EQ(far.status, 3);
  EXPECT_EQ(str(json(far.out), "left.status"), "too far");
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

// The tool's writer escapes its strings (the hand-written one it replaced did not, issue 12):
// an IK result whose message holds quotes, a backslash, a newline and a control character
// prints as JSON that reads back to the same message.
TEST(KinematicsTool, StringsAreEscaped) {
  kinematics::LegAngles bent;
  bent.hipPitch = -0.5;
  bent.kneePitch = 1.0;
  bent.anklePitch = -0.5;
  const Eigen::Isometry3d target = kinematics::soleInTorso(kinematics::Side::Left, bent);
  const kinematics::LegIKResult r = kinematics::solveLeg(kinematics::Side::Left, target);
  const std::string message = "say \"hi\" \\ C:\\path\nnext line\t\x01 end";
  const std::string text = kinjson::dump(kinjson::legResult(kinematics::Side::Left, r, target, message));
  EXPECT_NE(text.find(R"("message": "say \"hi\" \\ C:\\path\nnext line\t\u0001 end")"), std::string::npos)
      << text;
  const Json back = json(text);
  EXPECT_EQ(str(back, "message"), message);
  EXPECT_EQ(str(back, "status"), "ok");
}
