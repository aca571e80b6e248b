// The simulator's referee (issue 15): watches the ground truth of a match every 10 ms cycle and
// runs the game the GameController broadcasts (a gcsim::GameModel): the states and the halves,
// goals and kick-offs, the ball leaving the field, and the penalties a robot match needs. What it
// decides that a human referee would do with their hands - replace the ball, lift a penalised
// robot out, put it back, place robots at SET - comes back as actions for the simulation.
//
// Rules applied (the 2010 SPL rules as this project reads them; the 2010 rule book itself is not
// in shared/, so every figure below is an option, and the defaults are marked where unsure):
//  - States: INITIAL (initialS) -> READY (at most readyS) -> SET (setS) -> PLAYING; a half lasts
//    halfS of PLAYING time; FINISHED, a half-time break (halftimeS), the second half with the
//    teams' sides and the GameController's slots swapped, FINISHED. Kick-off: the blue team in
//    the first half, the red one in the second, then always the team scored against.
//  - SET: a robot in an illegal position (in the opponent's half, in the centre circle unless it
//    is the one kicking-off robot, a field player in its own goal box) is placed by hand at its
//    team's manual-placement spot (report §7.6.5's kick-off positions are behaviour's business).
//  - Goal: the whole ball past the goal line's outer edge, between the posts, below the bar:
//    score, READY, the other team kicks off, the ball back on the centre spot.
//  - Ball out (unsure: the rule book's exact throw-in spots): the whole ball past a side line or
//    a goal line without a goal. It is put back 1 m from where it left, towards the own goal of
//    the team that touched it last, on the field's edge (0.2 m inside the lines); the GameController
//    packet's dropInTeam/dropInTime say who and when.
//  - Penalties, each penaltyS (30 s, the rules' standard penalty): leaving the field (a robot's
//    ground point beyond the lines' outer edge by more than leaveMarginMm), illegal defender (a
//    field player's ground point in its own goal box while PLAYING), fallen longer than fallenS
//    (treated as a request for pick-up), stuck (moved less than 100 mm in stuckS of PLAYING;
//    0 disables it). A penalised robot is lifted (held 0.25 m above the carpet beside the field,
//    so its feet leave the ground as a referee's hands would do) and put back standing on the
//    side line of its own half, half-way between the penalty cross and the halfway line, on the
//    side away from the ball, facing into the field.
// Not applied: pushing, ball holding, obstruction, playing with hands, the goalie's privileges,
// timeouts, penalty shoot-outs, substitutes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "GameModel.hpp"
#include "MatchSetup.hpp"
#include "RobotXml.hpp"
#include "SimConfig.hpp"

namespace sim {


struct RobotTruthView {
  Team team = Team::Red;
  int player = 1;
  double x = 0, y = 0, heading = 0;  // mm, rad (ground truth, world frame)
  bool fallen = false;
};

struct BallTruthView {
  double x = 0, y = 0, z = 0;  // mm
};

struct RefereeActions {
  std::optional<std::pair<double, double>> placeBall;  // mm, at rest
  struct Placement {
    int robot;
    double x, y, heading;
  };
  std::vector<int> lift;               // hold these robots in the air (penalised)
  std::vector<Placement> place;        // put these down standing (unpenalised, or SET placement)
};

struct MatchEvent {
  double t = 0;                // s of match time (simulation time since the kick-off of t = 0)
  std::string kind;            // "goal", "ball_out", "penalty", "unpenalised", "state", "fall", "placed"
  int robot = -1;              // the robot concerned (the scorer: the last to touch the ball)
  Team team = Team::Red;       // the team concerned
  std::string detail;          // the state, the penalty's name, where the ball went out
};

struct MatchTally {
  int score[2] = {0, 0};                  // [Red, Blue]
  std::vector<int> falls;                 // per robot
  std::vector<int> penalties;             // per robot
  double possessionS[2] = {0, 0};         // time each team touched the ball last
  double playingS = 0;                    // PLAYING time so far
  bool finished = false;
};

class Referee {
 public:
  // robots: every robot of the match in SimWorld index order. ballRadiusMm: the simulated
  // ball's (SimConfig's ball.radius): "the whole ball over the line" needs it.
  Referee(const MatchRules& rules, const FieldGeometry& field, std::vector<RobotTruthView> robots,
          double ballRadiusMm = BallConfig{}.radius);

  // One 10 ms cycle at match time tS: returns what to do to the world before the next step.
  RefereeActions step(double tS, const BallTruthView& ball, const std::vector<RobotTruthView>& robots);

  gcsim::GameModel& game() { return game_; }
  const gcsim::GameModel& game() const { return game_; }
  const std::vector<MatchEvent>& events() const { return events_; }
  const MatchTally& tally() const { return tally_; }
  bool finished() const { return tally_.finished; }
  // Whether a robot is penalised (lifted out) now.
  bool penalised(int robot) const { return robots_.at(static_cast<std::size_t>(robot)).penalised; }
  // +1 if `team` attacks the +x goal in the current half, else -1.
  int attackSign(Team team) const;
  bool firstHalf() const { return firstHalf_; }
  // Where a referee puts a robot by hand at SET (indexInTeam counts the team's field players).
  RefereeActions::Placement manualSpot(int robot, int indexInTeam) const;

 private:
  enum class Phase { Initial, Ready, Set, Playing, HalfFinished, Halftime, Finished };
  struct RobotState {
    Team team;
    int player;
    bool penalised = false;
    double penaltyEndS = 0;
    bool wasFallen = false;
    double fallenSinceS = -1;
    double stuckRefX = 0, stuckRefY = 0, stuckSinceS = 0;
  };

  void enter(Phase p, double tS);
  void penalise(int robot, const char* penaltyName, double tS, RefereeActions& out);
  void setPlacement(const std::vector<RobotTruthView>& robots, RefereeActions& out, double tS);
  RefereeActions::Placement returnSpot(int robot, const BallTruthView& ball) const;
  void judgeBall(double tS, const BallTruthView& ball, const std::vector<RobotTruthView>& robots,
                 RefereeActions& out);
  void judgeRobots(double tS, const BallTruthView& ball, const std::vector<RobotTruthView>& robots,
                   RefereeActions& out);
  gcsim::TeamModel& teamModel(Team t);
  int teamNumber(Team t) const { return t == Team::Red ? rules_.redTeam : rules_.blueTeam; }
  void note(double tS, std::string kind, int robot, Team team, std::string detail);

  MatchRules rules_;
  FieldGeometry field_;
  double ballRadiusMm_;
  gcsim::GameModel game_;
  std::vector<RobotState> robots_;
  Phase phase_ = Phase::Initial;
  double phaseStartS_ = 0;
  double lastS_ = 0;
  bool firstHalf_ = true;
  Team kickoff_ = Team::Blue;
  int lastTouch_ = -1;  // robot index
  std::vector<MatchEvent> events_;
  MatchTally tally_;
};

const char* name(Team t);

}  // namespace sim
