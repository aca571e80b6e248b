// The competition kicks (§6.10), statically balanced as SlowWalk's are: rock the torso over the
// support foot, lift the kicking foot, draw it back, kick, replace it, put it down and rock
// back (levels 2-4 of Fig 6.22), every move a cosine (moveSin) at 100 Hz, the arms
// counter-balancing the leg. The request follows Appendix A.4: forward/left are where the
// ball is (robot frame, mm), turn the direction to kick it, power 0..1 its strength:
//   |turn| < 45 deg   forward kick with the foot on the ball's side (the ball at forward 135,
//                     left -60 for the right foot, §6.10.1);
//   turn >= 45 deg    sideways kick to the left with the left foot's outside (the ball beside it);
//   turn <= -45 deg   sideways kick to the right with the right foot.
// The kick action lasts kickPeriod = 0.9 - k power seconds (§6.10.1: k = 0.5; KickConfig has
// the simulator's k); the forward swing is a cosine from 60 mm behind to 140 mm forward, as
// the text of §6.10.1 says ([!] its Eq 6.12, -60 + 140 (1 - cos(angle))/2, would stop at 80).
// A kick plays to its end (stop() is not honoured half-way: the robot is on one leg); then it
// stands in the walk's stance, inactive, until asked for something else.
#pragma once

#include <array>
#include <cstdint>

#include "motion/generator/Generator.hpp"
#include "motion/walk/KickConfig.hpp"
#include "motion/walk/LegStance.hpp"

namespace walk {


class KickGenerator : public Generator {
 public:
  explicit KickGenerator(const KickConfig& config = {});
  JointValues makeJoints(const ActionCommand::All& request, const SensorValues& sensors,
                         Odometry& odometry) override;
  bool isActive() const override { return phase_ != Phase::Done; }
  void stop() override {}
  void reset() override;

  enum class Kind { ForwardLeft, ForwardRight, SideLeft, SideRight };
  enum class Phase { Start, Rock, Lift, Draw, Kick, Replace, Lower, Unrock, Done };
  Phase phase() const { return phase_; }
  Kind kind() const { return kind_; }
  double kickPeriod() const { return period_; }
  std::uint64_t kicks() const { return kicks_; }  // kick actions completed
  // Where the ball should be for each kick (robot frame, mm), the spot the swing meets it.
  static std::array<double, 2> ballSpot(Kind k);

 private:
  double phaseLength(Phase p) const;
  void place(double t);  // stance for the current phase at time t into it

  KickConfig c_;
  LegStance legs_;
  Phase phase_ = Phase::Start;
  Kind kind_ = Kind::ForwardRight;
  double t_ = 0, period_ = 0.65, blend_ = 0;
  Stance stance_;
  double rock_ = 0;  // mm the feet shift sideways (the torso over the support foot)
  std::array<float, body::Joints::NUM> from_{};
  std::uint64_t kicks_ = 0;
};

}  // namespace walk
