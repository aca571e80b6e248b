// A stand-in for runswift in the libagent tests: attaches with AgentTouch and AgentEffector
// (runswift's real classes), and follows a scripted motion so a test can SIGKILL it mid-motion.
//
//   fake_runswift --shm NAME --sem NAME [--frames N] [--no-request] [--timeout-ms T]
//
// Motion, like runswift's Motion thread clocked by AgentTouch::read():
//   until libagent hands over control ("standing"): hold the measured pose;
//   on standing: 1 s smoothstep from the measured pose to the report's stand (§6.11 .pos
//   example: arms 90 deg, hips -30, knees 60, ankles -30), like INITIAL;
//   then a slow sway: head yaw +-0.5 rad and shoulder pitch +-0.3 rad at 0.5 Hz.
// Stiffness 0.8, chest LED blue (so a test can see runswift's LEDs are forwarded).
// Exit codes: 0 after N frames, 3 refused by libagent's block (reason on stderr), 4 timeout.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numbers>
#include <string>

#include "block/AgentClient.hpp"
#include "motion/effector/AgentEffector.hpp"
#include "motion/touch/AgentTouch.hpp"

namespace {
using namespace body;
constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;

std::array<float, Joints::NUM> standPose() {
  std::array<float, Joints::NUM> p{};
  p[Joints::LShoulderPitch] = p[Joints::RShoulderPitch] = 90 * kDeg;
  p[Joints::LShoulderRoll] = 0.1f;
  p[Joints::RShoulderRoll] = -0.1f;
  p[Joints::LElbowRoll] = -0.1f;
  p[Joints::RElbowRoll] = 0.1f;
  p[Joints::LHipPitch] = p[Joints::RHipPitch] = -30 * kDeg;
  p[Joints::LKneePitch] = p[Joints::RKneePitch] = 60 * kDeg;
  p[Joints::LAnklePitch] = p[Joints::RAnklePitch] = -30 * kDeg;
  return p;
}

int usage() {
  std::fprintf(stderr, "usage: fake_runswift --shm NAME --sem NAME [--frames N] [--no-request] [--timeout-ms T]\n");
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  agentblock::AgentClientConfig cc;
  long frames = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--shm") cc.names.shm = next();
    else if (a == "--sem") cc.names.sem = next();
    else if (a == "--frames") frames = std::stol(next());
    else if (a == "--timeout-ms") cc.timeoutMs = std::stol(next());
    else if (a == "--no-request") cc.requestControl = false;
    else return usage();
  }

  std::shared_ptr<agentblock::AgentClient> client;
  try {
    client = std::make_shared<agentblock::AgentClient>(cc);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fake_runswift: refused: %s\n", e.what());
    return 3;
  }
  std::printf("attached %d\n", static_cast<int>(::getpid()));
  std::fflush(stdout);

  AgentTouch touch(client);
  AgentEffector effector(client);
  const auto stand = standPose();
  std::array<float, Joints::NUM> from{};
  long sinceStanding = -1;  // frames since the standing event, -1 before it
  JointValues joints;
  ActionCommand::LED leds;
  leds.chestButton = {false, false, true};
  try {
    for (long n = 0; frames < 0 || n < frames; ++n) {
      const TouchFrame f = touch.read();
      if (f.standing) {
        from = f.sensors.jointAngles;
        sinceStanding = 0;
      }
      if (sinceStanding < 0) {
        joints.angles = f.sensors.jointAngles;
      } else {
        const float t = static_cast<float>(sinceStanding) * 0.01f;  // s
        if (t < 1.0f) {
          const float w = t * t * (3 - 2 * t);
          for (std::size_t j = 0; j < Joints::NUM; ++j) joints.angles[j] = from[j] + (stand[j] - from[j]) * w;
        } else {
          const float phase = 2 * std::numbers::pi_v<float> * 0.5f * (t - 1.0f);
          joints.angles = stand;
          joints.angles[Joints::HeadYaw] = 0.5f * std::sin(phase);
          joints.angles[Joints::LShoulderPitch] = stand[Joints::LShoulderPitch] - 0.3f * std::sin(phase);
          joints.angles[Joints::RShoulderPitch] = stand[Joints::RShoulderPitch] - 0.3f * std::sin(phase);
        }
        ++sinceStanding;
      }
      joints.stiffnesses.fill(0.8f);
      effector.actuate(joints, leds);
    }
  } catch (const agentblock::AgentTimeout& e) {
    std::fprintf(stderr, "fake_runswift: %s\n", e.what());
    return 4;
  }
  return 0;
}
