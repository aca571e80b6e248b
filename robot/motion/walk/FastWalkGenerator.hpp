// FastWalk (§6.8, "Patter" in competition): an omni-directional, closed-loop walk on the
// inverted-pendulum model. Each 10 ms it follows the report's process (§6.8.1):
//   1-4, 9  take forward/left/turn/power, zero them when stopping, let power cap forward,
//           give the turn precedence (forward drops before the turn grows), and scale an
//           over-ambitious combination back;
//   5       move the walk's current forward/left/turn towards those targets gradually;
//   6-7     centre of pressure from the FSRs, filtered with the x-accelerometer (§6.8.4);
//   8, 11   advance the cycle timer, re-timed by the zero crossing of the coronal CoP;
//   10      the foot inside a turn steps shorter than the outer one;
//   12      odometry from what the stance foot did, times the slip factors;
//   13      stop once stopping and everything is back to zero;
//   14      each step starts from where the feet are (the half-cycle reset), so a re-timed
//           step never makes a foot jump;
//   15-16   stance for the step's phase -> leg IK;
//   17      minimal foot pressure: stand at low stiffness;
//   18      return the joints.
// A step (half cycle) lifts the swing foot sinusoidally (liftFrac of T), places it with two
// back-to-back parabolas (movFrac of T, centred), moves the stance foot back at constant
// speed (the hips travel at constant velocity, §6.6) and sways the torso over the stance foot.
#pragma once

#include <cstdint>

#include "motion/generator/Generator.hpp"
#include "motion/sensors/CentreOfPressure.hpp"
#include "motion/sensors/FallDetector.hpp"
#include "motion/walk/FastWalkConfig.hpp"
#include "motion/walk/LegStance.hpp"

namespace walk {

// What the walk is doing, for plots (§6.8.5), tests and the tools.
struct FastWalkState {
  double t = 0;            // s, the cycle timer (left step from 0, right step from T/2)
  bool leftPhase = true;   // the left foot is the swing foot
  bool walking = false;
  bool pickedUp = false;
  double forward = 0, left = 0, turn = 0;  // current walk values, per step
  double copX = 0, copY = 0;     // mm, raw CoP in the robot frame
  double filCopY = 0;            // mm, filtered coronal CoP (the synchronisation signal)
  double accX = 0;               // m/s^2
  double feedback = 0;           // rad added to both hip pitches
  double tiltPitch = 0, tiltRoll = 0;  // rad, measured torso tilt less the commanded lean
  double liftL = 0, liftR = 0;   // mm
  double lastStepS = 0;          // duration of the last completed step
  std::uint64_t steps = 0;       // steps completed
  std::uint64_t syncedSteps = 0; // ... of which ended on a CoP zero crossing
  Stance stance;
};

class FastWalkGenerator : public Generator {
 public:
  explicit FastWalkGenerator(const FastWalkConfig& config = {});
  JointValues makeJoints(const ActionCommand::All& request, const SensorValues& sensors,
                         Odometry& odometry) override;
  bool isActive() const override;
  void stop() override { stopping_ = true; }
  void reset() override;

  const FastWalkState& state() const { return s_; }
  const FastWalkConfig& config() const { return c_; }
  const LegStance& legs() const { return legs_; }

 private:
  struct Step {  // what a step does, fixed at its start (§6.8.1 step 14)
    double forward = 0, left = 0, turn = 0;
    FootPose left0, right0;  // where the feet were when it began
    double rock0 = 0;
  };
  enum class Mode { Blend, Standing, Walking, PickedUp };

  void targets(const ActionCommand::Body& b, double& f, double& l, double& t) const;
  void beginStep(bool left, bool synced);
  void stance(double tau);
  void feedback(const SensorValues& sensors, const motion_sensors::CentreOfPressure& cop);
  void odometry(Odometry& odo, const FootPose& stanceBefore, const FootPose& stanceAfter) const;
  JointValues output(const SensorValues& sensors);

  FastWalkConfig c_;
  LegStance legs_;
  motion_sensors::FallDetector detector_;
  Mode mode_ = Mode::Blend;
  bool stopping_ = false;
  Step step_;
  double stepStartT_ = 0;
  double lastFilCopY_ = 0;
  double filLow_ = 0, filHigh_ = 0, filAcc_ = 0;
  double blendT_ = 0;
  double rock_ = 0;    // mm, the coronal sway now (both feet shifted by it)
  double rampIn_ = 1;  // 0..1: lift and sway grow over the first step
  Stance restStart_;   // where the feet were when the walk stopped
  double restRock_ = 0, restT_ = 0;
  std::array<float, body::Joints::NUM> blendFrom_{};
  FastWalkState s_;
};

}  // namespace walk
