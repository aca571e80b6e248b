// A simulated SPL match (issue 15): the Referee on the world's ground truth each cycle, its
// decisions applied to the world (the ball replaced, penalised robots lifted and put back,
// robots placed at SET), and the GameController in the loop: the referee's game broadcast as the
// real protocol (v7 or v18) over UDP on loopback, 2 packets per simulated second and at once
// after every change, with the robots' return packets read back - so each runswift hears
// exactly what a robot on the field hears. It also listens to the robots' team packets on
// loopback (as a team-mate would) to measure how well each runswift is localised, and keeps the
// ball's and the robots' paths for a picture of each half.
#pragma once

#include <memory>
#include <string>

#include "Referee.hpp"
#include "Scenario.hpp"
#include "SimWorld.hpp"

namespace net {
class UdpSocket;
}

namespace sim {


// Adds the robots of a match to a scenario without [robot] sections: red players 1..n, then
// blue 1..n (player 1 the goalie), standing at their manual-placement spots.
void addMatchLineup(Scenario& scenario, const FieldGeometry& field);

class Match {
 public:
  Match(const MatchSetup& setup, const FieldGeometry& field, double ballRadiusMm, const Scenario& scenario);
  ~Match();

  // After a world step at match time tS (simulation seconds since t = 0).
  void cycle(SimWorld& world, double tS);

  const Referee& referee() const { return referee_; }
  bool finished() const { return referee_.finished(); }
  std::uint64_t packetsSent() const { return sent_; }
  std::uint64_t returnsReceived() const { return returns_; }
  // Each robot shown online by the GameController (a return packet within 2 s).
  std::vector<bool> online() const;
  // The results as JSON: score, goals (time, team, scorer), penalties, falls per robot,
  // possession, the events; wallSeconds and simulatedSeconds as given.
  std::string resultsJson(double simulatedSeconds, double wallSeconds) const;
  // Lines for the simulator's summary.
  std::string summaryText() const;
  // One PNG per half of the ball's (orange) and the robots' (team colour) true paths on the
  // field, at `prefix`-half1.png and -half2.png; returns the files written.
  std::vector<std::string> writePathPngs(const std::string& prefix) const;

  // Localisation quality (kLocalisedMm): from each robot's newest team packet (at most 1 s old)
  // against the ground truth, over the PLAYING time the robot was on the field.
  static constexpr double kLocalisedMm = 300;
  struct LocalisationTally {
    double countedS = 0;    // PLAYING, not penalised
    double localisedS = 0;  // of which the newest pose was within kLocalisedMm of the truth
    double heardS = 0;      // of which a pose (at most 1 s old) was heard at all
    double mirroredS = 0;   // of which the pose was within kLocalisedMm of the truth turned by pi
                            // (the field's symmetry: the wrong half), not of the truth
    double localisedHalfS[2] = {0, 0};  // localisedS in the first and the second half
    std::uint64_t packets = 0;
    double sumErrorMm = 0;  // over the packets heard while counted
    std::uint64_t errorSamples = 0;
  };
  const std::vector<LocalisationTally>& localisation() const { return loc_; }
  struct PathPoint {
    float x, y;  // mm, world frame
  };
  // Per half (0, 1): every 100 ms of PLAYING, the ball then each robot.
  const std::vector<std::vector<PathPoint>>& paths(int half) const { return paths_[half]; }

 private:
  void send(double tS);
  void hearTeam(const SimWorld& world, double tS);

  MatchSetup setup_;
  Referee referee_;
  std::vector<RobotTruthView> views_;
  FieldGeometry field_;
  std::unique_ptr<net::UdpSocket> socket_;
  std::unique_ptr<net::UdpSocket> teamSocket_;  // the robots' team packets, heard on loopback
  struct Heard {
    double atS = -1;  // when the newest packet came (-1: none)
    double x = 0, y = 0, theta = 0;  // its pose, runswift's field frame
    bool converged = false;
  };
  std::vector<Heard> heard_;
  std::vector<LocalisationTally> loc_;
  std::vector<std::vector<PathPoint>> paths_[2];
  std::uint64_t cycles_ = 0;
  std::uint32_t destination_ = 0;
  double nextSendS_ = 0;
  gc::GameState lastState_ = gc::GameState::Initial;
  std::uint64_t sent_ = 0, returns_ = 0;
};

}  // namespace sim
