// A simulated SPL match (issue 15): the Referee on the world's ground truth each cycle, its
// decisions applied to the world (the ball replaced, penalised robots lifted and put back,
// robots placed at SET), and the GameController in the loop: the referee's game broadcast as the
// real protocol (v7 or v18) over UDP on loopback, 2 packets per simulated second and at once
// after every change, with the robots' return packets read back - so each runswift hears
// exactly what a robot on the field hears.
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
  Match(const MatchSetup& setup, const FieldGeometry& field, const Scenario& scenario);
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

 private:
  void send(double tS);

  MatchSetup setup_;
  Referee referee_;
  std::vector<RobotTruthView> views_;
  std::unique_ptr<net::UdpSocket> socket_;
  std::uint32_t destination_ = 0;
  double nextSendS_ = 0;
  gc::GameState lastState_ = gc::GameState::Initial;
  std::uint64_t sent_ = 0, returns_ = 0;
};

}  // namespace sim
