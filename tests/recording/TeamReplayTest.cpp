// Team-mates and the game in recordings and replay (issue 18): two red robots in the simulator
// (the real runswift and libagent.so, rendered cameras, lockstep), their team packets on the
// simulation's own loopback port, both recording. Robot 0's perception records must hold what it
// heard from robot 1 (the poses robot 1's own recording says it had), and the game state its
// chest button changed (no GameController: the SPL button interface, §3.4.1). A replay of robot
// 0's recording with the team and GameController threads off must hand Perception the recorded
// team data and game state frame by frame (replay.teamandgame), and without it must not.
//
// The recording is kept in the build tree (TEAM_RECORDING) for Off-Nao's field-view test
// (tests/offnao/TeamFieldViewTest.cpp, the ctest fixture offnao_team_recording).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <array>
#include <map>
#include <set>
#include <sstream>

#include "../support/ReplayCommand.hpp"
#include "SimLoopSupport.hpp"
#include "recording/RecordCodec.hpp"
#include "recording/RecordingFile.hpp"
#include "../support/TextFile.hpp"

namespace {

using namespace recording;


std::vector<PerceptionRecord> perceptionRecords(const std::string& path) {
  std::vector<PerceptionRecord> out;
  RecordingReader r(path);
  while (auto rec = r.next())
    if (rec->type == "perception") out.push_back(decodePerception(rec->body));
  return out;
}

struct Replayed {
  int exitCode = -1;
  std::string output;
  std::vector<PerceptionRecord> perception;
};

Replayed replay(const std::string& recording, const std::string& out, const std::string& dir, const std::string& extra) {
  const std::string log = out + ".out";
  const std::string cmd = testsupport::replayCommand(RUNSWIFT_PATH, SOURCE_DIR, recording, out, dir, "--player.number 2 " + extra);
  Replayed r;
  const int status = std::system(cmd.c_str());
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.output = testsupport::readText(log);
  if (std::filesystem::exists(out)) r.perception = perceptionRecords(out);
  return r;
}

// The parts of the team section a replay must reproduce (all of it but nothing is left out).
nlohmann::json teamOf(const PerceptionRecord& p) {
  nlohmann::json j = encode(p.team);
  j["nowUs"] = p.teamNowUs;
  return j;
}

TEST(TeamReplay, TeamMatesAndTheGameAreRecordedAndReplayed) {
  sim::Scenario sc = simloop::scenario("cameras.scn");
  sc.duration = 4;
  sim::SimulationOptions o = simloop::options("teamreplay");
  const std::string dir = o.runDir;
  std::filesystem::create_directories(dir);
  const std::string rec0 = dir + "/robot0.rsrec", rec1 = dir + "/robot1.rsrec";
  sc.robots.clear();
  sim::ScenarioRobot a;
  a.player = 2;
  a.x = -1500;
  a.args = {"--record.path", rec0, "--default.body", "STAND", "--behaviour.skill", "Stand"};
  sim::ScenarioRobot b = a;
  b.player = 3;
  b.x = -500;
  b.y = 1200;
  b.headingDeg = -90;
  b.args = {"--record.path", rec1, "--record.frameevery", "0", "--default.body", "STAND", "--behaviour.skill", "Stand"};
  sc.robots = {a, b};
  // Robot 0's chest button at 1.2 s and 2.4 s: penalised, then PLAYING (no GameController).
  for (double t : {1.2, 2.4}) {
    sim::ScenarioEvent e;
    e.at = t;
    e.kind = sim::ScenarioEvent::Kind::Press;
    e.robot = 0;
    e.button = sim::Button::Chest;
    e.seconds = 0.1;
    sc.events.push_back(e);
  }
  // The team threads on (the simulation's own port, loopback broadcast: Simulation.cpp); no
  // Off-Nao stream.
  o.runswiftArgs = {"--debug.offnaotransmitter", "false"};
  {
    sim::Simulation s(simloop::config(), sc, o);
    s.run();
  }
  ASSERT_TRUE(std::filesystem::exists(rec0)) << testsupport::readText(dir + "/robot0/runswift.out");
  ASSERT_TRUE(std::filesystem::exists(rec1)) << testsupport::readText(dir + "/robot1/runswift.out");
  const std::vector<PerceptionRecord> p0 = perceptionRecords(rec0), p1 = perceptionRecords(rec1);
  ASSERT_GT(p0.size(), 60u);

  // 1. Robot 0 heard robot 1 (player 3): every pose it heard is one robot 1's localisation had.
  std::set<std::uint32_t> sequences;
  std::set<gc::GameState> states;
  bool sawPenalised = false;
  int withMate = 0, poseMatches = 0, unmatched = 0, beforeFirstCycle = 0;
  for (const PerceptionRecord& p : p0) {
    states.insert(p.game.state);
    sawPenalised |= p.game.penalised;
    EXPECT_FALSE(p.team.mates[2].present) << "its own packets are not a team-mate's";
    const teamcomm::Teammate& m = p.team.mates[3];
    if (!m.present) continue;
    ++withMate;
    sequences.insert(m.packet.sequence);
    EXPECT_EQ(m.packet.player, 3);
    // Robot 1's transmitter sends from its start, before its first Perception cycle wrote a pose:
    // those first packets carry the own section's initial (0, 0, 0).
    if (m.packet.pose == std::array<float, 3>{}) {
      ++beforeFirstCycle;
      continue;
    }
    bool found = false;
    for (const PerceptionRecord& q : p1)
      if (std::fabs(q.localisation.pose.x - m.packet.pose[0]) < 0.01f &&
          std::fabs(q.localisation.pose.y - m.packet.pose[1]) < 0.01f &&
          std::fabs(q.localisation.pose.theta - m.packet.pose[2]) < 1e-4f) {
        found = true;
        break;
      }
    poseMatches += found;
    if (!found && unmatched++ < 3)
      std::printf("  unmatched: packet %u at %lld us: %.2f %.2f %.4f (robot 1's records %lld..%lld us)\n", m.packet.sequence,
                  static_cast<long long>(m.sentUs), m.packet.pose[0], m.packet.pose[1], m.packet.pose[2],
                  static_cast<long long>(p1.front().timestampUs), static_cast<long long>(p1.back().timestampUs));
  }
  std::printf("robot 0: %zu perception records, %d with player 3 present (%zu packets), %d of them a pose robot 1 "
              "recorded, %d its initial pose; game states seen: %zu\n",
              p0.size(), withMate, sequences.size(), poseMatches, beforeFirstCycle, states.size());
  EXPECT_GT(withMate, static_cast<int>(p0.size()) / 2);
  EXPECT_GE(sequences.size(), 10u);  // 5 a second for 3+ s
  EXPECT_EQ(poseMatches + beforeFirstCycle, withMate);
  EXPECT_GT(poseMatches, withMate / 2);
  EXPECT_TRUE(sawPenalised);
  EXPECT_TRUE(states.count(gc::GameState::Playing)) << "two chest clicks without a GameController: PLAYING";

  // For Off-Nao's field-view test.
  std::error_code ec;
  std::filesystem::copy_file(rec0, TEAM_RECORDING, std::filesystem::copy_options::overwrite_existing, ec);
  EXPECT_FALSE(ec) << TEAM_RECORDING << ": " << ec.message();

  // 2. The replay (team and GameController threads off) gives Perception the recorded inputs.
  const Replayed r = replay(rec0, dir + "/replay.rsrec", dir, "");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("of the frames came with their recorded team and game"), std::string::npos) << r.output;
  std::map<std::int64_t, const PerceptionRecord*> recorded;  // by frame stamp
  for (const PerceptionRecord& p : p0)
    if (p.newFrame) recorded[p.frameUs] = &p;
  int compared = 0, differing = 0, replayedMate = 0;
  std::set<gc::GameState> replayedStates;
  for (const PerceptionRecord& p : r.perception) {
    const auto it = recorded.find(p.frameUs);
    if (!p.newFrame || it == recorded.end()) continue;
    ++compared;
    replayedStates.insert(p.game.state);
    replayedMate += p.team.mates[3].present;
    const bool same = teamOf(p) == teamOf(*it->second) && encode(p.game) == encode(it->second->game);
    if (!same && differing++ < 3)
      ADD_FAILURE() << "frame at " << p.frameUs << ": replayed\n"
                    << teamOf(p).dump() << "\n" << encode(p.game).dump() << "\nrecorded\n"
                    << teamOf(*it->second).dump() << "\n" << encode(it->second->game).dump();
  }
  std::printf("replay: %d frames compared, %d with another team or game than recorded\n", compared, differing);
  EXPECT_GE(compared, static_cast<int>(recorded.size()) - 2);
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(replayedMate, withMate);
  EXPECT_EQ(replayedStates, states);

  // 3. Without replay.teamandgame the replay hears nobody and its game never started.
  const Replayed live = replay(rec0, dir + "/replay-live.rsrec", dir, "--replay.teamandgame false");
  ASSERT_EQ(live.exitCode, 0) << live.output;
  int liveMate = 0, livePlaying = 0;
  for (const PerceptionRecord& p : live.perception) {
    liveMate += p.team.mates[3].present;
    livePlaying += p.game.state == gc::GameState::Playing;
  }
  EXPECT_EQ(liveMate, 0);
  EXPECT_EQ(livePlaying, 0);
}

}  // namespace
