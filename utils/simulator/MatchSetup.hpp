// What a scenario's [match] section sets (issue 15): the rules the Referee applies (Referee.hpp
// says which 2010 rules those are), where the GameController's and the team's packets go, and
// the arguments every robot's runswift gets.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sim {

struct MatchRules {
  int playersPerTeam = 3;      // the 2010 rules; up to 5 a side here
  int redTeam = 19, blueTeam = 20;  // SPL team numbers
  double halfS = 600;          // PLAYING time of a half (digest §3.3: 600)
  double initialS = 2;         // INITIAL before the first READY (the robots are switched on)
  double readyS = 45;          // READY at most (2010: 45 s, unsure)
  double setS = 5;             // SET
  double halftimeS = 5;        // the break between the halves (a simulated one need not be long)
  double penaltyS = 30;        // every penalty (2010 standard penalty)
  double fallenS = 15;         // fallen this long: lifted out as a request for pick-up (unsure)
  double stuckS = 0;           // moved less than 100 mm in this much PLAYING time (0: off)
  double leaveMarginMm = 150;  // a robot's ground point this far beyond the lines has left
  int gcVersion = 7;           // the GameController's protocol (7 or 18)
  bool bothGoalsYellow = false;  // v7: the 2013 GameController's default goal colours
};

struct MatchSetup {
  MatchRules rules;
  // GameController data and (v7) return packets, and team packets. 0 (the default): a free port
  // of this simulation's own (Simulation picks it), so that two simulations on one host do not
  // hear each other; the scenario's gc_port / team_port name one (a real GameController's 3838).
  std::uint16_t gcPort = 0;
  std::uint16_t teamPort = 0;
  std::vector<std::string> args;    // for every robot's runswift
  std::vector<std::string> redArgs, blueArgs;  // then these for one team's (e.g. a team that stands)
};

}  // namespace sim
