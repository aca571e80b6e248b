// The behaviour runtime in-process (§3.3): the behaviour.* options and their errors, the
// inotify folder watcher, the one-interpreter guard, and PythonBehaviour loading, reloading,
// falling back to the safe command on a broken file or an exception, and recovering; then the
// real behaviours/ folder's top-level skill ticking on a snapshot.
#include <gtest/gtest.h>

#include <boost/program_options.hpp>
#include <filesystem>
#include <fstream>
#include <thread>
#include <unistd.h>

#include "perception/behaviour/BehaviourConfig.hpp"
#include "perception/behaviour/BehaviourStage.hpp"
#include "perception/behaviour/FolderWatcher.hpp"
#include "perception/behaviour/PythonBehaviour.hpp"
#include "../support/ErrorText.hpp"

namespace fs = std::filesystem;
namespace po = boost::program_options;
using behaviour::BehaviourConfig;
using behaviour::PythonBehaviour;

namespace {

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("rs-beh-" + std::to_string(getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

po::variables_map parse(std::vector<std::string> args) {
  po::options_description desc;
  behaviour::addBehaviourOptions(desc);
  std::vector<const char*> argv = {"x"};
  for (auto& a : args) argv.push_back(a.c_str());
  po::variables_map vm;
  po::store(po::parse_command_line(static_cast<int>(argv.size()), argv.data(), desc), vm);
  po::notify(vm);
  return vm;
}

std::string errorOf(std::vector<std::string> args) {
  return testsupport::errorText<std::invalid_argument>([&] { behaviour::behaviourConfig(parse(std::move(args))); }, "");
}

// A bridge.py of its own: the skill returns the body action named in probe.py.
constexpr const char* kBridge =
    "import robot\n"
    "import probe\n"
    "class Skill:\n"
    "    def tick(self, snap):\n"
    "        r = robot.Request()\n"
    "        r.command.body.actionType = robot.ActionType.__members__[probe.action(snap)]\n"
    "        r.command.body.forward = probe.FORWARD\n"
    "        r.camera = robot.Camera.bottom\n"
    "        return r\n"
    "def make(name, player, team):\n"
    "    return Skill()\n";

std::string probe(const std::string& action, int forward) {
  return "FORWARD = " + std::to_string(forward) + "\ndef action(snap):\n    return '" + action + "'\n";
}

// Ticks until the behaviour's inotify has seen the edit and the reload ran (the reload waits
// for a cycle without new events).
behaviour::Request tickUntil(PythonBehaviour& b, const behaviour::Snapshot& s,
                             const std::function<bool(const behaviour::Request&)>& done) {
  behaviour::Request r;
  for (int i = 0; i < 200; ++i) {
    r = b.tick(s);
    if (done(r)) return r;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return r;
}

}  // namespace

TEST(BehaviourConfig, DefaultsAndErrorsNameTheKey) {
  const BehaviourConfig d = behaviour::behaviourConfig(parse({}));
  EXPECT_EQ(d.skill, "GameController");
  if (!fs::is_directory(d.path)) {  // a workstation: no robot folder, the default.* action
    EXPECT_FALSE(d.enabled);
    EXPECT_NE(d.note.find("absent"), std::string::npos) << d.note;
  }
  EXPECT_NE(errorOf({"--behaviour.path", "/nonexistent/behaviours"}).find("behaviour.path"), std::string::npos);
  EXPECT_NE(errorOf({"--behaviour.skill", "Game Controller"}).find("behaviour.skill"), std::string::npos);
  EXPECT_NE(errorOf({"--behaviour.maxtickms", "0"}).find("behaviour.maxtickms"), std::string::npos);
  EXPECT_NE(errorOf({"--behaviour.tracemaxkb", "0"}).find("behaviour.tracemaxkb"), std::string::npos);
  const fs::path dir = tempDir("cfg");
  const BehaviourConfig c = behaviour::behaviourConfig(parse({"--behaviour.path", dir.string(), "--behaviour.skill", "Striker"}));
  EXPECT_TRUE(c.enabled);
  EXPECT_EQ(c.skill, "Striker");
  const BehaviourConfig none = behaviour::behaviourConfig(parse({"--behaviour.skill", "none"}));
  EXPECT_FALSE(none.enabled);
  fs::remove_all(dir);
}

TEST(FolderWatcher, SeesPythonChangesInSubfoldersOnly) {
  const fs::path dir = tempDir("watch");
  fs::create_directories(dir / "skills");
  behaviour::FolderWatcher w(dir.string());
  EXPECT_FALSE(w.changed());
  write(dir / "notes.txt", "x");
  EXPECT_FALSE(w.changed());
  write(dir / "skills" / "a.py", "x = 1\n");
  EXPECT_TRUE(w.changed());
  EXPECT_FALSE(w.changed());  // each change once
  fs::create_directories(dir / "roles");
  w.changed();
  write(dir / "roles" / "b.py", "y = 2\n");
  EXPECT_TRUE(w.changed()) << "a folder created later is watched too";
  fs::rename(dir / "roles" / "b.py", dir / "b.py");
  EXPECT_TRUE(w.changed());
  EXPECT_THROW(behaviour::FolderWatcher("/nonexistent/folder"), std::runtime_error);
  fs::remove_all(dir);
}

TEST(PythonInterpreter, OnePerProcess) {
  behaviour::processInterpreter();
  EXPECT_TRUE(behaviour::PythonInterpreter::exists());
  EXPECT_THROW(behaviour::PythonInterpreter(), std::logic_error);
  behaviour::processInterpreter();  // the same one again: fine
}

TEST(PythonBehaviour, ReloadsAnEditedFileFallsBackOnErrorsAndRecovers) {
  const fs::path dir = tempDir("reload");
  write(dir / "bridge.py", kBridge);
  write(dir / "probe.py", probe("WALK", 10));
  BehaviourConfig c;
  c.path = dir.string();
  c.skill = "Probe";
  PythonBehaviour b(c, 2, 19);
  behaviour::Snapshot s;
  ASSERT_TRUE(b.healthy()) << b.lastError();
  behaviour::Request r = b.tick(s);
  EXPECT_EQ(r.command.body.actionType, ActionCommand::Body::WALK);
  EXPECT_EQ(r.command.body.forward, 10);
  EXPECT_EQ(r.camera, kinematics::Camera::Bottom);

  // An edit is picked up: a different value from the same file.
  write(dir / "probe.py", probe("WALK", 42));
  r = tickUntil(b, s, [](const behaviour::Request& q) { return q.command.body.forward == 42; });
  EXPECT_EQ(r.command.body.forward, 42);
  EXPECT_EQ(b.stats().loads, 2u);

  // A syntax error: the safe command (stand, head still), no exception out.
  write(dir / "probe.py", "def action(snap:\n");
  r = tickUntil(b, s, [&](const behaviour::Request&) { return !b.healthy(); });
  EXPECT_FALSE(b.healthy());
  EXPECT_NE(b.lastError().find("SyntaxError"), std::string::npos) << b.lastError();
  EXPECT_EQ(r.command.body.actionType, ActionCommand::Body::STAND);
  EXPECT_TRUE(r.command.head.isRelative);
  EXPECT_EQ(r.command.head.yaw, 0.0f);
  EXPECT_EQ(b.tick(s).command.body.actionType, ActionCommand::Body::STAND);

  // Fixed: plays again.
  write(dir / "probe.py", probe("WALK", 7));
  r = tickUntil(b, s, [](const behaviour::Request& q) { return q.command.body.actionType == ActionCommand::Body::WALK; });
  EXPECT_TRUE(b.healthy());
  EXPECT_EQ(r.command.body.forward, 7);

  // An exception inside a tick, and a name the C++ enum does not have: the safe command.
  write(dir / "probe.py", "FORWARD = 1\ndef action(snap):\n    return 1 / 0\n");
  r = tickUntil(b, s, [&](const behaviour::Request&) { return !b.healthy(); });
  EXPECT_NE(b.lastError().find("ZeroDivisionError"), std::string::npos) << b.lastError();
  EXPECT_EQ(r.command.body.actionType, ActionCommand::Body::STAND);
  write(dir / "probe.py", probe("WLAK", 1));
  r = tickUntil(b, s, [&](const behaviour::Request&) { return b.stats().loads == 5 && !b.healthy(); });
  EXPECT_NE(b.lastError().find("WLAK"), std::string::npos) << b.lastError();
  EXPECT_EQ(r.command.body.actionType, ActionCommand::Body::STAND);
  EXPECT_GE(b.stats().errors, 3u);
  fs::remove_all(dir);
}

TEST(PythonBehaviour, AMissingBridgeIsAnErrorNotACrash) {
  const fs::path dir = tempDir("empty");
  BehaviourConfig c;
  c.path = dir.string();
  PythonBehaviour b(c, 2, 19);
  EXPECT_FALSE(b.healthy());
  EXPECT_NE(b.lastError().find("bridge"), std::string::npos) << b.lastError();
  EXPECT_EQ(b.tick({}).command.body.actionType, ActionCommand::Body::STAND);
  fs::remove_all(dir);
}

TEST(PythonBehaviour, TheRealBehavioursPlayTheGameStates) {
  BehaviourConfig c;
  c.path = BEHAVIOURS_DIR;
  c.skill = "GameController";
  behaviour::StageSettings settings{true, c, 2, 19};
  behaviour::BehaviourStage stage(settings, {});
  ASSERT_TRUE(stage.pythonBehaviour()->healthy()) << stage.pythonBehaviour()->lastError();
  MotionBlackboard motion;
  loc::LocalisationState loc;
  loc.converged = true;
  loc.pose = {-1000, 0, 0, {100 * 100, 0, 0, 0, 100 * 100, 0, 0, 0, 0.01f}};
  gc::GameInfo game;
  behaviour::SnapshotInputs in;
  in.motion = &motion;
  in.localisation = &loc;
  in.game = &game;
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(stage.tick(in).command.body.actionType, ActionCommand::Body::STAND) << "INITIAL stands";
  // PLAYING with the ball ahead: the robot goes for it.
  game.state = gc::GameState::Playing;
  loc.ballRr.valid = true;
  loc.ballRr.x = 1500;
  loc.ballRr.framesSinceSeen = 0;
  loc.ballEgo.valid = true;
  loc.ballEgo.x = 500;
  behaviour::Request r;
  for (int i = 0; i < 30; ++i) r = stage.tick(in);
  ASSERT_TRUE(stage.pythonBehaviour()->healthy()) << stage.pythonBehaviour()->lastError();
  EXPECT_TRUE(r.command.body.actionType == ActionCommand::Body::FAST ||
              r.command.body.actionType == ActionCommand::Body::WALK)
      << ActionCommand::name(r.command.body.actionType);
  EXPECT_GT(r.command.body.forward, 0);
  // Penalised: stand, head still.
  game.penalised = true;
  r = stage.tick(in);
  EXPECT_EQ(r.command.body.actionType, ActionCommand::Body::STAND);
  EXPECT_TRUE(r.command.head.isRelative);
  EXPECT_EQ(stage.pythonBehaviour()->stats().errors, 0u);
}

// behaviour.trace: a line per tick naming the skill's states and the chosen command, and a
// cap (behaviour.tracemaxkb) after which the file ends with a note and grows no more.
TEST(PythonBehaviour, TheTraceNamesStatesAndCommandsAndStopsAtItsCap) {
  const fs::path dir = tempDir("trace");
  BehaviourConfig c;
  c.path = BEHAVIOURS_DIR;
  c.skill = "Striker";
  c.trace = (dir / "trace.txt").string();
  c.traceMaxKb = 4;
  behaviour::StageSettings settings{true, c, 2, 19};
  behaviour::BehaviourStage stage(settings, {});
  ASSERT_TRUE(stage.pythonBehaviour()->healthy()) << stage.pythonBehaviour()->lastError();
  MotionBlackboard motion;
  loc::LocalisationState loc;
  gc::GameInfo game;
  game.state = gc::GameState::Playing;
  behaviour::SnapshotInputs in;
  in.motion = &motion;
  in.localisation = &loc;
  in.game = &game;
  for (int i = 0; i < 200; ++i) stage.tick(in);
  EXPECT_EQ(stage.pythonBehaviour()->stats().errors, 0u) << stage.pythonBehaviour()->lastError();
  std::ifstream f(c.trace);
  std::string first, line, last;
  std::getline(f, first);
  while (std::getline(f, line)) last = line;
  EXPECT_NE(first.find("ball[state=scan]"), std::string::npos) << first;
  EXPECT_NE(first.find("PLAYING"), std::string::npos) << first;
  EXPECT_NE(last.find("tracemaxkb"), std::string::npos) << last;
  EXPECT_LE(fs::file_size(c.trace), 4u * 1024 + 200);
  fs::remove_all(dir);
}

TEST(BehaviourStage, WithoutPythonPublishesTheDefaultAction) {
  ActionCommand::Body walk;
  walk.actionType = ActionCommand::Body::WALK;
  walk.forward = 70;
  behaviour::BehaviourStage stage({}, walk);
  EXPECT_FALSE(stage.python());
  const behaviour::Request r = stage.tick({});
  EXPECT_EQ(r.command.body.actionType, ActionCommand::Body::WALK);
  EXPECT_EQ(r.command.body.forward, 70);
}
