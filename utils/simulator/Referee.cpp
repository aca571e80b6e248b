#include "Referee.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "GameScript.hpp"
#include "gamecontroller/GameControlV7.hpp"

namespace sim {
namespace {
constexpr double kTouchMm = 250;   // a robot's ground point this close to the ball touches it
constexpr double kEdgeInsetMm = 200;  // a replaced ball lies this far inside the lines
constexpr double kStuckMm = 100;
}  // namespace

const char* name(Team t) { return t == Team::Red ? "red" : "blue"; }

Referee::Referee(const MatchRules& rules, const FieldGeometry& field, std::vector<RobotTruthView> robots,
                 double ballRadiusMm)
    : rules_(rules), field_(field), ballRadiusMm_(ballRadiusMm) {
  if (rules_.gcVersion != 7 && rules_.gcVersion != 18)
    throw std::invalid_argument("match: gc_version must be 7 or 18, not " + std::to_string(rules_.gcVersion));
  if (rules_.playersPerTeam < 1 || rules_.playersPerTeam > 5)
    throw std::invalid_argument("match: players must be 1..5 a side");
  if (!(rules_.halfS > 0) || rules_.penaltyS < 0 || rules_.readyS < 0 || rules_.setS < 0 ||
      rules_.initialS < 0 || rules_.halftimeS < 0 || rules_.fallenS <= 0 || rules_.stuckS < 0)
    throw std::invalid_argument("match: durations must be positive (half, fallen) or >= 0 (the rest)");
  if (rules_.redTeam == rules_.blueTeam)
    throw std::invalid_argument("match: the two teams need different team numbers");
  for (const RobotTruthView& r : robots) robots_.push_back(RobotState{r.team, r.player});
  tally_.falls.assign(robots_.size(), 0);
  tally_.penalties.assign(robots_.size(), 0);

  // The GameController's view: the blue team in slot 0 (it kicks off first), as GameModel's own
  // default pairing has it (the blue team's goal is the blue one).
  game_.teams[0].number = static_cast<std::uint8_t>(rules_.blueTeam);
  game_.teams[0].colour = gc::TeamColour::Blue;
  game_.teams[1].number = static_cast<std::uint8_t>(rules_.redTeam);
  game_.teams[1].colour = gc::TeamColour::Red;
  game_.playersPerTeam = static_cast<std::uint8_t>(rules_.playersPerTeam);
  game_.secsRemaining = rules_.halfS;
  game_.bothGoalsYellow = rules_.bothGoalsYellow;
  game_.state = gc::GameState::Initial;
  game_.kickingTeam = rules_.blueTeam;
}

int Referee::attackSign(Team team) const {
  // The blue team defends the blue goal in the first half; the blue goal is at -x when the
  // yellow one is at +x (SimConfig's field.yellow_goal_at_positive_x).
  int blueAttacks = field_.yellowGoalAtPositiveX ? +1 : -1;
  if (!firstHalf_) blueAttacks = -blueAttacks;
  return team == Team::Blue ? blueAttacks : -blueAttacks;
}

gcsim::TeamModel& Referee::teamModel(Team t) {
  gcsim::TeamModel* m = game_.team(teamNumber(t));
  if (!m) throw std::logic_error("referee: team " + std::to_string(teamNumber(t)) + " not in the game");
  return *m;
}

void Referee::note(double tS, std::string kind, int robot, Team team, std::string detail) {
  events_.push_back(MatchEvent{tS, std::move(kind), robot, team, std::move(detail)});
}

void Referee::enter(Phase p, double tS) {
  phase_ = p;
  phaseStartS_ = tS;
  gc::GameState s = gc::GameState::Initial;
  switch (p) {
    case Phase::Initial: s = gc::GameState::Initial; break;
    case Phase::Ready: s = gc::GameState::Ready; break;
    case Phase::Set: s = gc::GameState::Set; break;
    case Phase::Playing: s = gc::GameState::Playing; break;
    case Phase::HalfFinished:
    case Phase::Halftime:
    case Phase::Finished: s = gc::GameState::Finished; break;
  }
  if (s != game_.state) note(tS, "state", -1, kickoff_, std::string(gc::name(s)));
  game_.state = s;
  game_.kickingTeam = teamNumber(kickoff_);
  if (p == Phase::Finished) tally_.finished = true;
}

RefereeActions::Placement Referee::manualSpot(int robot, int indexInTeam) const {
  const RobotState& r = robots_.at(static_cast<std::size_t>(robot));
  const double own = -attackSign(r.team);  // the sign of x towards our own goal
  const double halfL = field_.length / 2;
  const double heading = own > 0 ? M_PI : 0.0;  // facing the opponent's goal
  if (r.player == 1) return {robot, own * (halfL - 300), 0, heading};
  // Field players: the kicking team's first one just behind the ball inside the centre circle,
  // the rest spread over the own half.
  static const double spots[][2] = {{1500, 0}, {1200, 1000}, {1200, -1000}, {2000, 600}, {2000, -600}};
  if (r.team == kickoff_ && indexInTeam == 0) return {robot, own * 250, 0, heading};
  const auto& s = spots[std::min<std::size_t>(static_cast<std::size_t>(indexInTeam), 4)];
  return {robot, own * s[0], s[1], heading};
}

RefereeActions::Placement Referee::returnSpot(int robot, const BallTruthView& ball) const {
  const RobotState& r = robots_.at(static_cast<std::size_t>(robot));
  const double own = -attackSign(r.team);
  const double side = ball.y > 0 ? -1.0 : 1.0;  // the side line away from the ball
  const double x = own * field_.penaltyCrossX / 2;
  return {robot, x, side * (field_.width / 2 - 100), side > 0 ? -M_PI / 2 : M_PI / 2};
}

void Referee::penalise(int robot, const char* penaltyName, double tS, RefereeActions& out) {
  RobotState& r = robots_.at(static_cast<std::size_t>(robot));
  if (r.penalised) return;
  r.penalised = true;
  r.penaltyEndS = tS + rules_.penaltyS;
  r.fallenSinceS = -1;
  int code = gcsim::penaltyCode(penaltyName, rules_.gcVersion);
  if (code < 0) code = gc::v7::kPenaltyManual;
  gcsim::TeamModel& t = teamModel(r.team);
  if (r.player >= 1 && r.player <= static_cast<int>(gcsim::kMaxPlayers))
    t.players[static_cast<std::size_t>(r.player - 1)] =
        gcsim::PlayerModel{static_cast<std::uint16_t>(code), rules_.penaltyS, true};
  ++tally_.penalties[static_cast<std::size_t>(robot)];
  note(tS, "penalty", robot, r.team, penaltyName);
  out.lift.push_back(robot);
}

void Referee::setPlacement(const std::vector<RobotTruthView>& robots, RefereeActions& out, double tS) {
  // At SET a referee places every robot that is not in a legal position.
  const double circleR = field_.centreCircleDiameter / 2;
  int inCircle[2] = {0, 0};
  int indexInTeam[2] = {0, 0};
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotState& r = robots_[i];
    const int ti = r.team == Team::Red ? 0 : 1;
    const int idx = r.player == 1 ? -1 : indexInTeam[ti]++;
    if (r.penalised) continue;
    const RobotTruthView& v = robots[i];
    const double toward = attackSign(r.team);
    const bool ownHalf = v.x * toward <= 0;
    const bool circle = std::hypot(v.x, v.y) < circleR;
    const bool kickerAllowed = r.team == kickoff_ && circle && inCircle[ti] == 0;
    const double ownLine = -toward * field_.length / 2;
    const bool inOwnBox = std::fabs(v.y) < field_.goalBoxWidth / 2 &&
                          std::fabs(v.x - ownLine) < field_.goalBoxLength;
    bool legal = ownHalf && (!circle || kickerAllowed) && !(r.player != 1 && inOwnBox) && !v.fallen;
    if (circle && legal) ++inCircle[ti];
    if (!legal) {
      out.place.push_back(manualSpot(static_cast<int>(i), std::max(idx, 0)));
      note(tS, "placed", static_cast<int>(i), r.team, "manual placement at SET");
    }
  }
}

void Referee::judgeBall(double tS, const BallTruthView& ball, const std::vector<RobotTruthView>& robots,
                        RefereeActions& out) {
  // Who touched it last: the nearest robot whose ground point is within kTouchMm.
  double best = kTouchMm;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (robots_[i].penalised) continue;
    const double d = std::hypot(robots[i].x - ball.x, robots[i].y - ball.y);
    if (d < best) {
      best = d;
      lastTouch_ = static_cast<int>(i);
    }
  }
  if (phase_ != Phase::Playing) return;

  const double r = ballRadiusMm_;  // the whole ball over the line
  const double halfL = field_.length / 2, halfW = field_.width / 2;
  const double postInner = field_.goalWidth / 2 - field_.goalPostDiameter / 2;
  if (std::fabs(ball.x) > halfL + r) {
    const int goalSign = ball.x > 0 ? +1 : -1;
    if (std::fabs(ball.y) < postInner && ball.z < field_.goalPostHeight) {
      const Team scorer = attackSign(Team::Red) == goalSign ? Team::Red : Team::Blue;
      const Team other = scorer == Team::Red ? Team::Blue : Team::Red;
      ++tally_.score[scorer == Team::Red ? 0 : 1];
      gcsim::TeamModel& t = teamModel(scorer);
      if (t.score < 255) ++t.score;
      note(tS, "goal", lastTouch_, scorer,
           std::to_string(tally_.score[0]) + ":" + std::to_string(tally_.score[1]) + " (red:blue)");
      kickoff_ = other;
      out.placeBall = std::make_pair(0.0, 0.0);
      lastTouch_ = -1;
      enter(Phase::Ready, tS);
      return;
    }
  }
  if (std::fabs(ball.x) > halfL + r || std::fabs(ball.y) > halfW + r) {
    double x = std::clamp(ball.x, -halfL, halfL), y = std::clamp(ball.y, -halfW, halfW);
    std::string who = "nobody";
    if (lastTouch_ >= 0) {
      const Team t = robots_[static_cast<std::size_t>(lastTouch_)].team;
      x += -attackSign(t) * 1000;  // 1 m towards its own goal
      who = name(t);
      game_.dropInTeam = teamNumber(t);
    }
    x = std::clamp(x, -(halfL - kEdgeInsetMm), halfL - kEdgeInsetMm);
    y = std::clamp(y, -(halfW - kEdgeInsetMm), halfW - kEdgeInsetMm);
    game_.lastDropInS = game_.elapsedS;
    note(tS, "ball_out", lastTouch_, lastTouch_ >= 0 ? robots_[static_cast<std::size_t>(lastTouch_)].team : Team::Red,
         "over the " + std::string(std::fabs(ball.y) > halfW + r ? "side" : "goal") + " line, last touched by " + who);
    out.placeBall = std::make_pair(x, y);
    lastTouch_ = -1;
  }
}

void Referee::judgeRobots(double tS, const BallTruthView& ball, const std::vector<RobotTruthView>& robots,
                          RefereeActions& out) {
  const bool active = phase_ == Phase::Ready || phase_ == Phase::Set || phase_ == Phase::Playing;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    RobotState& r = robots_[i];
    const RobotTruthView& v = robots[i];
    if (r.penalised) {
      if (tS >= r.penaltyEndS) {
        r.penalised = false;
        teamModel(r.team).players[static_cast<std::size_t>(r.player - 1)] = gcsim::PlayerModel{};
        out.place.push_back(returnSpot(static_cast<int>(i), ball));
        r.stuckRefX = out.place.back().x;
        r.stuckRefY = out.place.back().y;
        r.stuckSinceS = tS;
        r.wasFallen = false;
        note(tS, "unpenalised", static_cast<int>(i), r.team, "back at the side line");
      }
      continue;
    }
    if (v.fallen && !r.wasFallen) {
      ++tally_.falls[i];
      note(tS, "fall", static_cast<int>(i), r.team, "");
    }
    r.wasFallen = v.fallen;
    if (!active) continue;
    if (v.fallen) {
      if (r.fallenSinceS < 0) r.fallenSinceS = tS;
      if (tS - r.fallenSinceS > rules_.fallenS) {
        penalise(static_cast<int>(i), "REQUEST_FOR_PICKUP", tS, out);
        continue;
      }
    } else {
      r.fallenSinceS = -1;
    }
    const double halfL = field_.length / 2, halfW = field_.width / 2, m = rules_.leaveMarginMm;
    if (phase_ != Phase::Set && (std::fabs(v.x) > halfL + m || std::fabs(v.y) > halfW + m)) {
      penalise(static_cast<int>(i), "LEAVING_THE_FIELD", tS, out);
      continue;
    }
    if (phase_ != Phase::Playing) {
      r.stuckRefX = v.x;
      r.stuckRefY = v.y;
      r.stuckSinceS = tS;
      continue;
    }
    const double ownLine = -attackSign(r.team) * halfL;
    if (r.player != 1 && std::fabs(v.y) < field_.goalBoxWidth / 2 &&
        std::fabs(v.x - ownLine) < field_.goalBoxLength && std::fabs(v.x) < halfL) {
      penalise(static_cast<int>(i), "ILLEGAL_DEFENDER", tS, out);
      continue;
    }
    if (std::hypot(v.x - r.stuckRefX, v.y - r.stuckRefY) > kStuckMm) {
      r.stuckRefX = v.x;
      r.stuckRefY = v.y;
      r.stuckSinceS = tS;
    } else if (rules_.stuckS > 0 && tS - r.stuckSinceS > rules_.stuckS) {
      penalise(static_cast<int>(i), "INACTIVE_PLAYER", tS, out);
    }
  }
}

RefereeActions Referee::step(double tS, const BallTruthView& ball, const std::vector<RobotTruthView>& robots) {
  if (robots.size() != robots_.size())
    throw std::invalid_argument("referee: " + std::to_string(robots.size()) + " robots given, the match has " +
                                std::to_string(robots_.size()));
  RefereeActions out;
  const double dt = std::max(0.0, tS - lastS_);
  lastS_ = tS;
  game_.advance(dt);  // the half's clock (while PLAYING) and the penalties' counters
  if (phase_ == Phase::Playing) {
    tally_.playingS += dt;
    if (lastTouch_ >= 0) tally_.possessionS[robots_[static_cast<std::size_t>(lastTouch_)].team == Team::Red ? 0 : 1] += dt;
  }
  switch (phase_) {
    case Phase::Initial:
      if (tS - phaseStartS_ >= rules_.initialS) {
        out.placeBall = std::make_pair(0.0, 0.0);
        enter(Phase::Ready, tS);
      }
      break;
    case Phase::Ready:
      if (tS - phaseStartS_ >= rules_.readyS) {
        enter(Phase::Set, tS);
        setPlacement(robots, out, tS);
        out.placeBall = std::make_pair(0.0, 0.0);
      }
      break;
    case Phase::Set:
      if (tS - phaseStartS_ >= rules_.setS) enter(Phase::Playing, tS);
      break;
    case Phase::Playing:
      if (game_.secsRemaining <= 0) enter(firstHalf_ ? Phase::HalfFinished : Phase::Finished, tS);
      break;
    case Phase::HalfFinished:
      if (tS - phaseStartS_ >= rules_.halftimeS) {
        // The second half: sides change, the GameController swaps its slots, the red team kicks off.
        firstHalf_ = false;
        game_.firstHalf = false;
        game_.swapSlots();
        game_.secsRemaining = rules_.halfS;
        kickoff_ = Team::Red;
        for (std::size_t i = 0; i < robots_.size(); ++i) {
          if (robots_[i].penalised) continue;
          int idx = 0;
          for (std::size_t j = 0; j < i; ++j) idx += robots_[j].team == robots_[i].team && robots_[j].player != 1;
          out.place.push_back(manualSpot(static_cast<int>(i), idx));
        }
        out.placeBall = std::make_pair(0.0, 0.0);
        enter(Phase::Initial, tS);
      }
      break;
    case Phase::Halftime:
    case Phase::Finished: break;
  }
  judgeRobots(tS, ball, robots, out);
  judgeBall(tS, ball, robots, out);
  return out;
}

}  // namespace sim
