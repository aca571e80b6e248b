// The safety stop (§3.1.1): "a slow transition to a stable position where the robot is
// crouching down supported by both its legs and its arms", then the stiffness is lowered.
//
// The crouch is computed from the joint limits (body::Joints::limits, Aldebaran's V3.2 model),
// keeping kLimitMargin away from every end stop so no motor is driven into its stop (stall
// current heats it):
//   knee pitch   = min(L, R knee max) - margin       =  2.0126 rad (115.3 deg)
//   ankle pitch  = max(L, R ankle min) + margin      = -1.0863 rad (-62.2 deg)
//   hip pitch    = -(knee + ankle) - kTorsoLean      = -1.4263 rad (-81.7 deg)
//                  (hip + knee + ankle = -lean: the torso leans forward by kTorsoLean = 0.5 rad,
//                   28.6 deg, over the feet)
//   hip yaw-pitch, hip roll, ankle roll = 0 (feet parallel, hip-width apart)
//   shoulder pitch = pi/2 - kTorsoLean               =  1.0708 rad (61.4 deg): the arms hang
//                  straight down in the world, beside the thighs
//   shoulder roll  = L min + margin' / R max - margin' = +-0.0587 rad: just clear of the body
//   elbow yaw 0, elbow roll = L max - margin' / R min + margin' = -+0.0587 rad (nearly straight)
//   head yaw 0, head pitch 0
// (margin' = 0.05 rad for the arm joints whose range ends at 0.5 deg from straight.)
// With the report's link lengths (§3.1: tibia 102.74, thigh 100, foot height 45.11 mm) the hip
// ends 153 mm above the sole and 11 mm in front of the ankle; the shoulders 315 mm up and 100 mm
// forward, so the 204 mm arms reach down to the knees: the forearms rest against the outside of
// the thighs and the CoM is low and over the feet. These numbers are this implementation's;
// the simulator (issue 4) is where they are checked against physics.
//
// The transition: every joint follows a smoothstep (3s^2 - 2s^3) from where it is to the
// crouch, over max(agent.sit_min_seconds, the time at which the fastest-moving joint peaks at
// agent.sit_velocity_fraction of its velocity limit). Then, holding the crouch, the stiffness
// ramps linearly from agent.sit_stiffness to 0 over agent.relax_seconds (the held joints to agent.sit_hold_stiffness).
//
// What the simulator found (issue 4, utils/simulator kill.scn; libagent/README.md has the
// figures): no limp crouch stays up there. Limp, the hips fold onto their stops (-1.536 rad), the
// upper body's CoM (~140 mm above the hips) then lies ahead of the knees, the knees unfold and
// the robot dives forward; upright (lean 0) it tips backwards over its heels. §3.1.1's support
// by the arms needs self-contact (forearms on thighs), which the simulator does not model. So,
// the Agent holds by default (agent.sit_hold_stiffness 0.3; it keeps writing hold()):
// the crouch leans only kHoldTorsoLean, so the upper body stays nearly over the hips and the
// hip torque is small; the knees and ankles go limp and rest on their end stops (gravity pushes
// them into the stops, so they need no current), and only the joints that have no stop to rest
// on -- hip pitches, HipYawPitch, hip and ankle rolls -- keep holdStiffness. At 0.3 that drew
// 0.86 A in all (HipYawPitch 0.33 A, hip pitches 0.23-0.25 A) for 600 simulated seconds, the
// hottest joint 28.6 deg C from 27 (steady state ~29: 3 ohm x 0.33^2 A x 6 K/W), well under
// §3.1.1's 70 deg C warning. Holding only the hip pitches and HipYawPitch
// it fell after 38 s; leaning 0.3 it fell within 7 s.
#pragma once

#include <array>

#include "core/CommandGuard.hpp"

namespace libagent {

inline constexpr float kLimitMargin = 0.1f;      // rad, legs
inline constexpr float kArmLimitMargin = 0.05f;  // rad, arm joints that end near straight
inline constexpr float kTorsoLean = 0.5f;        // rad, forward
inline constexpr float kHoldTorsoLean = 0.1f;    // rad, forward, when the end holds (above)

// The crouch above, in body::Joints order, the torso leaning `lean` forward.
JointArray crouchPose(float lean = kTorsoLean);

// The joints that keep SitConfig::holdStiffness at the end: those with no end stop to rest on.
bool heldAfterSit(std::size_t joint);

struct SitConfig {
  float cycleSeconds = 0.01f;
  float minSeconds = 2.0f;
  float velocityFraction = 0.25f;
  float stiffness = 0.6f;
  float relaxSeconds = 1.0f;
  float holdStiffness = 0.0f;  // 0: end limp; > 0: heldAfterSit joints end at this, lean kHoldTorsoLean
};

class SafetySit {
 public:
  // Starts from `from` (where each joint is: its last command if it was stiff, else measured).
  void start(const JointArray& from, const SitConfig& config);
  // Advances one cycle and writes this cycle's command.
  void step(JointArray& angles, JointArray& stiffnesses);
  // The end state, for every cycle after done(): the crouch at the held stiffnesses (all 0
  // unless SitConfig::holdStiffness > 0).
  void hold(JointArray& angles, JointArray& stiffnesses) const;

  bool relaxing() const { return cycle_ >= sitCycles_; }
  bool done() const { return cycle_ >= sitCycles_ + relaxCycles_; }
  int sitCycles() const { return sitCycles_; }
  int relaxCycles() const { return relaxCycles_; }

 private:
  JointArray from_{}, to_{}, end_{};
  SitConfig config_{};
  int sitCycles_ = 0, relaxCycles_ = 0, cycle_ = 0;
};

}  // namespace libagent
