// Python's time per behaviour tick with the real behaviours/ (issue 14: p99 <= 3 ms): the
// GameController skill in PLAYING, the ball moving about in front of the robot, team-mates
// present, N ticks; prints the distribution of PythonBehaviour's own measurement.
//   behaviour_bench [--ticks N] [--skill NAME] [--path DIR]
#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "perception/behaviour/BehaviourStage.hpp"
#include "perception/behaviour/PythonBehaviour.hpp"
#include "utils/options.hpp"

int main(int argc, char** argv) {
  behaviour::BehaviourConfig c;
  namespace po = boost::program_options;
  po::options_description desc("behaviour_bench [options]");
  desc.add_options()("help,h", "this help")
      ("ticks", po::value<int>()->default_value(3000), "behaviour ticks timed")
      ("skill", po::value<std::string>(&c.skill)->default_value(c.skill), "the skill to run")
      ("path", po::value<std::string>(&c.path)->default_value(BEHAVIOURS_DIR), "the behaviours/ folder");
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("behaviour_bench", argc, argv, desc, vm)) return *exit;
  const int ticks = vm["ticks"].as<int>();
  if (ticks <= 0) {
    std::fprintf(stderr, "behaviour_bench: --ticks must be > 0\n");
    return 2;
  }
  behaviour::BehaviourStage stage({true, c, 2, 19}, {});
  if (!stage.pythonBehaviour()->healthy()) {
    std::fprintf(stderr, "behaviour_bench: %s\n", stage.pythonBehaviour()->lastError().c_str());
    return 1;
  }
  MotionBlackboard motion;
  PerceptionBlackboard perception;
  loc::LocalisationState loc;
  loc.converged = true;
  loc.pose = {-1500, -300, 0.2f, {150 * 150, 0, 0, 0, 150 * 150, 0, 0, 0, 0.02f}};
  loc.numObstacles = 2;
  loc.obstacles[0] = {800, 400, 1e4f, 0, 5, loc::ObstacleType::Red, false};
  loc.obstacles[1] = {2000, -900, 1e4f, 3, 5, loc::ObstacleType::Red, false};
  gc::GameInfo game;
  game.state = gc::GameState::Playing;
  teamcomm::TeamData team;
  for (int p : {3, 4}) {
    team.mates[p].present = true;
    team.mates[p].packet.player = static_cast<std::uint8_t>(p);
    team.mates[p].packet.pose = {-500.0f * p, 300.0f, 0};
    team.mates[p].packet.ballRr = {1500, 0.3f};
    team.mates[p].packet.ballAgeMs = 100;
  }
  ButtonPresses buttons;
  for (int i = 0; i < ticks; ++i) {
    const double t = i / 30.0;
    motion.sensorTimestamp = static_cast<rstime::Microseconds>(t * 1e6);
    loc.ballRr.valid = true;
    loc.ballRr.x = 700 + 500 * static_cast<float>(std::sin(t * 0.3));
    loc.ballRr.y = 400 * static_cast<float>(std::cos(t * 0.2));
    loc.ballRr.framesSinceSeen = (i / 90) % 3 == 2 ? (i % 90) : 0;  // lost now and then
    loc.ballEgo.valid = true;
    loc.ballEgo.x = loc.pose.x + loc.ballRr.x;
    loc.ballEgo.y = loc.pose.y + loc.ballRr.y;
    behaviour::SnapshotInputs in;
    in.motion = &motion;
    in.perception = &perception;
    in.localisation = &loc;
    in.game = &game;
    in.team = &team;
    in.buttons = &buttons;
    in.teamClockNowUs = motion.sensorTimestamp;
    stage.tick(in);
  }
  const behaviour::PythonBehaviour& b = *stage.pythonBehaviour();
  std::vector<rstime::Microseconds> v = b.recentTickTimesUs();
  std::sort(v.begin(), v.end());
  const auto pct = [&](double p) { return v[std::min(v.size() - 1, static_cast<std::size_t>(p * v.size()))]; };
  std::printf("behaviour_bench: %s from %s, %zu ticks, errors %llu\n", c.skill.c_str(), c.path.c_str(),
              v.size(), static_cast<unsigned long long>(b.stats().errors));
  std::printf("  Python tick us: median %lld  p90 %lld  p99 %lld  max %lld\n", static_cast<long long>(pct(0.5)),
              static_cast<long long>(pct(0.9)), static_cast<long long>(pct(0.99)), static_cast<long long>(v.back()));
  if (b.stats().errors) std::printf("  last error: %s\n", b.lastError().c_str());
  return b.stats().errors ? 1 : 0;
}
