// §3.3.1 with the real runswift: a behaviour file edited while runswift runs is picked up; a
// broken file leaves the robot standing (the safe command) and runswift running, and says so
// once; the fixed file restores play. runswift runs offline (Null touch and effector, no
// camera, no network threads) on a copy of behaviours/ with a probe skill added to its registry.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>
#include "../support/ChildProcess.hpp"
#include "../support/TextFile.hpp"

namespace fs = std::filesystem;

namespace {

using testsupport::readText;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The probe: a top-level skill whose body action is ACTION.
std::string probe(const std::string& action) {
  return "from command import Body, Command\n"
         "ACTION = '" + action + "'\n"
         "class Probe:\n"
         "    def tick(self, world):\n"
         "        return Command(body=Body(ACTION, 10, 0, 0))\n";
}

class Reload : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rs-reload-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "config");
    fs::copy(BEHAVIOURS_DIR, dir_ / "behaviours", fs::copy_options::recursive);
    for (const auto& e : fs::recursive_directory_iterator(dir_ / "behaviours"))
      if (e.path().filename() == "__pycache__") fs::remove_all(e.path());
    std::ofstream(dir_ / "behaviours" / "registry.py", std::ios::app)
        << "\nfrom probe import Probe\nSKILLS['Probe'] = Probe\n";
    write(probe("WALK"));
  }
  void TearDown() override {
    rs_.reset();  // killed if still running
    fs::remove_all(dir_);
  }
  void write(const std::string& text) {
    // As an editor saves: a new file renamed over the old one.
    const fs::path tmp = dir_ / "behaviours" / ".probe.py.tmp";
    std::ofstream(tmp) << text;
    fs::rename(tmp, dir_ / "behaviours" / "probe.py");
  }
  void start() {
    std::vector<std::string> args = {
        RUNSWIFT_BIN, "--config-dir", (dir_ / "config").string(), "--robot", "testbot",
        "--touch", "Null", "--effector", "Null", "--camera", "none",
        "--debug.log", "INFO", "--debug.logpath", (dir_ / "log").string(), "--speech.output", "log",
        "--debug.naotransmitter", "false", "--debug.naoreceiver", "false",
        "--gamecontroller.connect", "false",
        "--behaviour.path", (dir_ / "behaviours").string(), "--behaviour.skill", "Probe"};
    rs_ = std::make_unique<testsupport::ChildProcess>(args, dir_ / "out");
  }
  bool alive() { return rs_ && rs_->running(); }
  std::string log() { return readText(dir_ / "log" / "behaviour.log"); }
  std::string speech() { return readText(dir_ / "log" / "utils.log"); }
  // Waits (up to 20 s) until the behaviour log holds `what` `n` times.
  bool waitFor(const std::string& what, std::size_t n = 1) {
    for (int i = 0; i < 400; ++i) {
      if (count(log(), what) >= n) return true;
      if (!alive()) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }

  fs::path dir_;
  std::unique_ptr<testsupport::ChildProcess> rs_;
};

}  // namespace

TEST_F(Reload, EditedBrokenAndFixedFilesWhileRunswiftRuns) {
  // A runswift built without the behaviour stage wired into Perception has no behaviour.*
  // options: nothing to test yet (said, not passed).
  const std::string help = dir_.string() + "/help";
  if (std::system((std::string(RUNSWIFT_BIN) + " --help > " + help + " 2>&1").c_str()) != 0 ||
      readText(help).find("--behaviour.path") == std::string::npos)
    GTEST_SKIP() << RUNSWIFT_BIN << " has no behaviour.path option (the behaviour stage is not wired in)";
  start();
  ASSERT_TRUE(waitFor("body WALK")) << log() << readText(dir_ / "out");
  EXPECT_TRUE(waitFor("loaded Probe"));

  // Edited: the new action is picked up without a restart.
  write(probe("SLOW"));
  ASSERT_TRUE(waitFor("body SLOW")) << log();
  EXPECT_TRUE(waitFor("(load 2)"));

  // Broken: stands (the safe command), says so once, and runswift keeps running.
  write("from command import Body, Command\nclass Probe:\n    def tick(self, world:\n");
  ASSERT_TRUE(waitFor("body STAND (safe command)")) << log();
  EXPECT_NE(log().find("SyntaxError"), std::string::npos) << log();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_TRUE(alive());
  write("class Probe:\n    def tick(self, world):\n        raise RuntimeError('still broken')\n");
  ASSERT_TRUE(waitFor("still broken")) << log();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_TRUE(alive());
  EXPECT_EQ(count(speech(), "SAY: behaviour error"), 1u) << speech();

  // Fixed: plays again.
  write(probe("WALK"));
  ASSERT_TRUE(waitFor("body WALK", 2)) << log();
  EXPECT_TRUE(alive());
  EXPECT_EQ(count(speech(), "SAY: behaviour restored"), 1u) << speech();

  rs_->signal(SIGINT);
  EXPECT_EQ(rs_->wait(), 0) << rs_->output();
  EXPECT_NE(readText(dir_ / "out").find("perception"), std::string::npos);
}
