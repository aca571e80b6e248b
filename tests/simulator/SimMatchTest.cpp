// A whole short match (issue 15) with six real runswifts and libagent.so, refereed by the
// simulator with the GameController in the loop over UDP on loopback: it runs to FINISHED,
// every runswift ends with exit code 0, every robot is heard by the GameController (its ALIVE
// return packets, so it heard the GameController's packets), and the same seed in lockstep
// gives the same match.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <sstream>

#include "../support/FreePort.hpp"
#include "../support/TextFile.hpp"
#include "gamecontroller/GameControlV7.hpp"
#include "Match.hpp"
#include "SimLoopSupport.hpp"
#include "transmitter/UdpSocket.hpp"

namespace {

// A UDP port nobody on this host uses now (the kernel's choice), so that side-by-side tests do not
// hear each other's GameController.
using testsupport::freeUdpPort;

sim::Scenario shortMatch() {
  sim::Scenario sc = simloop::scenario("match.scn");
  sim::MatchSetup& m = *sc.match;
  m.rules.halfS = 3;
  m.rules.initialS = 0.5;
  m.rules.readyS = 1;
  m.rules.setS = 1;
  m.rules.halftimeS = 1;
  m.gcPort = freeUdpPort();
  m.teamPort = freeUdpPort();
  sc.duration = 60;  // the match ends itself at about 13 s
  sc.cameras = false;  // match.scn renders cameras; the machinery is the point here (and fast)
  // match.scn's robots play the Python behaviours; these tests are about the referee, the
  // GameController and the results, so the robots walk the default action, as before.
  m.args = {"--default.body", "WALK", "--default.forward", "40"};
  return sc;
}

struct Played {
  std::string results;
  sim::SimulationSummary summary;
  std::vector<bool> online;
  std::string runDir;
};

Played play(const std::string& tag, const std::string& cameras = "off") {
  sim::SimulationOptions o = simloop::options(tag);
  o.runswiftArgs.clear();  // the GameController and team threads are the point here
  sim::Scenario sc = shortMatch();
  if (!sim::setCameras(sc, cameras)) throw std::invalid_argument("cameras " + cameras);
  sim::Simulation s(simloop::config(), sc, o);
  Played p;
  p.summary = s.run();
  p.online = s.match()->online();
  p.results = s.match()->resultsJson(0, 0);
  p.runDir = o.runDir;
  return p;
}

// The parts of the results that must not depend on the wall clock.
std::string deterministicPart(const std::string& json) {
  std::string out;
  std::istringstream in(json);
  for (std::string line; std::getline(in, line);)
    // Also what the robots' team packets tell (when each arrives depends on the wall clock).
    if (line.find("\"returns\"") == std::string::npos && line.find("online_at_end") == std::string::npos &&
        line.find("localised_seconds") == std::string::npos && line.find("pose_heard_seconds") == std::string::npos &&
        line.find("mirrored_seconds") == std::string::npos &&
        line.find("team_packets") == std::string::npos && line.find("mean_error_mm") == std::string::npos)
      out += line + "\n";
  return out;
}

}  // namespace

TEST(SimMatch, ShortMatchRunsToFinishedWithTheGameControllerInTheLoop) {
  const Played a = play("match");
  ASSERT_EQ(a.summary.robots.size(), 6u);
  EXPECT_NE(a.results.find("\"finished\": true"), std::string::npos) << a.results;
  EXPECT_NEAR(a.summary.simulatedSeconds, 13, 1.5);
  for (std::size_t i = 0; i < a.summary.robots.size(); ++i) {
    EXPECT_EQ(a.summary.robots[i].runswift, "exit code 0") << "robot" << i << ": " << a.runDir;
    EXPECT_TRUE(a.online[i]) << "robot" << i << " never reached the GameController";
  }
  EXPECT_NE(a.results.find("\"red\": 19"), std::string::npos);

  // The same seed in lockstep: the same score, events and paths (the results hold the ball's and
  // every robot's path, 10 points a second).
  EXPECT_NE(a.results.find("\"halves\""), std::string::npos);
  const Played b = play("match2");
  EXPECT_EQ(deterministicPart(a.results), deterministicPart(b.results));
  for (std::size_t i = 0; i < a.summary.robots.size(); ++i)
    EXPECT_NEAR(a.summary.robots[i].end.x, b.summary.robots[i].end.x, 1.0) << "robot" << i;
}

// A scripted ball rolled over the goal line during PLAYING: a goal, then READY with the other
// team's kick-off, in the GameController packets runswift receives (a socket bound as runswift
// binds it: the loopback broadcast address, the match's GameController port), and runswift's own
// GameController thread goes to READY again.
TEST(SimMatch, ABallOverTheGoalLineIsAGoalThenReadyWithTheOtherTeamsKickOff) {
  sim::Scenario sc = shortMatch();
  sc.match->rules.playersPerTeam = 1;
  sc.match->rules.halfS = 20;
  sim::SimulationOptions o = simloop::options("goal");
  o.runswiftArgs = {"--debug.log", "INFO"};
  sim::Simulation s(simloop::config(), sc, o);
  net::UdpSocket::Options lo;
  lo.bindAddress = "127.255.255.255";
  lo.port = sc.match->gcPort;
  net::UdpSocket asRunswift(lo);
  s.start();
  const gcsim::GameModel& game = s.match()->referee().game();
  for (int c = 0; c < 2000 && game.state != gc::GameState::Playing; ++c) s.cycle();
  ASSERT_EQ(game.state, gc::GameState::Playing);
  while (asRunswift.receive(0)) {
  }
  // Just short of the +x goal line between the posts (beside the goalie standing on it), rolling in.
  const sim::FieldGeometry field = simloop::config().field;
  s.world().placeBall(field.length / 2 - 100, 450, 1500, 0);
  const int scorer = s.match()->referee().attackSign(sim::Team::Red) > 0 ? gc::v7::kTeamRed : gc::v7::kTeamBlue;
  const int other = scorer == gc::v7::kTeamRed ? gc::v7::kTeamBlue : gc::v7::kTeamRed;
  bool goalSeen = false;
  for (int c = 0; c < 300 && !goalSeen; ++c) {
    s.cycle();
    while (auto d = asRunswift.receive(0)) {
      const auto p = gc::v7::decode(d->bytes);
      if (!p) continue;
      int score = 0;
      for (const auto& t : p->teams) score += t.teamColour == scorer ? t.score : 0;
      if (score == 1 && p->state == 1 /* READY */) {
        EXPECT_EQ(p->kickOffTeam, other) << "the team scored against kicks off";
        goalSeen = true;
      }
    }
  }
  ASSERT_TRUE(goalSeen) << "no READY packet with the goal in it";
  // runswift heard it: its GameController thread logged READY a second time.
  for (int c = 0; c < 100; ++c) s.cycle();
  s.stop();
  const std::string text = testsupport::readText(o.runDir + "/robot0/log/gamecontroller.log");
  const std::size_t playing = text.find("game state: playing");
  ASSERT_NE(playing, std::string::npos) << text;
  EXPECT_NE(text.find("game state: ready", playing), std::string::npos) << text;
  bool goalEvent = false;
  for (const sim::MatchEvent& e : s.match()->referee().events()) goalEvent |= e.kind == "goal";
  EXPECT_TRUE(goalEvent);
}

// Perfect perception in lockstep: the same seed gives the same score, events and paths again
// (its noise is drawn in robot order each frame time from the scenario's seed).
TEST(SimMatch, PerfectPerceptionMatchesRepeatWithTheSameSeed) {
  const Played a = play("perfect1", "perfect");
  for (std::size_t i = 0; i < a.summary.robots.size(); ++i)
    EXPECT_EQ(a.summary.robots[i].runswift, "exit code 0") << "robot" << i << ": " << a.runDir;
  EXPECT_GT(a.summary.robots[0].cameraFrames, 300u) << "detections at 30 a simulated second";
  const Played b = play("perfect2", "perfect");
  EXPECT_EQ(deterministicPart(a.results), deterministicPart(b.results));
}
