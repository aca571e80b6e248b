// Options (§3.5): the four layers in order and every error case, each naming where.
#include <gtest/gtest.h>
#include <unistd.h>

#include <boost/program_options/value_semantic.hpp>
#include <filesystem>
#include <fstream>

#include "utils/options.hpp"
#include "../support/TestDir.hpp"
#include "../support/ErrorText.hpp"

namespace fs = std::filesystem;
namespace po = options::po;

class OptionsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testsupport::freshTestDir("rs-options");
    options::addGeneralOptions(desc_);
    desc_.add_options()
        ("player.number", po::value<int>()->default_value(2), "")
        ("player.team", po::value<int>()->default_value(19), "")
        ("debug.log", po::value<std::string>()->default_value("SILENT"), "")
        ("debug.log.motion", po::value<bool>()->default_value(false), "")
        ("motion.touch", po::value<std::string>()->default_value("Agent"), "");
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }

  options::Loaded load(std::vector<std::string> args, std::string robot = "testbot") {
    std::vector<const char*> argv = {"runswift"};
    for (auto& a : args) argv.push_back(a.c_str());
    options::LoadSettings s;
    s.configDir = dir_.string();
    s.robotName = robot;
    s.aliases = {{"touch", "motion.touch"}};
    return options::load(static_cast<int>(argv.size()), argv.data(), desc_, s);
  }

  std::string errorOf(std::vector<std::string> args) {
    return testsupport::errorText<options::Error>([&] { load(std::move(args)); }, "");
  }

  fs::path dir_;
  po::options_description desc_;
};

TEST_F(OptionsTest, DefaultsWhenNoFiles) {
  const auto l = load({});
  EXPECT_EQ(l.get<int>("player.number"), 2);
  EXPECT_EQ(l.get<std::string>("motion.touch"), "Agent");
  EXPECT_TRUE(l.filesRead.empty());
  EXPECT_EQ(l.describe("player.number"), "player.number (default)");
}

TEST_F(OptionsTest, EachLayerOverridesTheOneBelow) {
  write("runswift.cfg", "[player]\nnumber=3\nteam=7\n[debug]\nlog=ERROR\nlog.motion=TRUE\n");
  write("testbot.cfg", "[player]\nnumber=4\n[debug]\nlog=WARNING\n");
  const auto l = load({"--debug.log", "DEBUG1"});
  EXPECT_EQ(l.get<int>("player.team"), 7);                     // runswift.cfg over default
  EXPECT_EQ(l.get<int>("player.number"), 4);                   // robot file over runswift.cfg
  EXPECT_EQ(l.get<std::string>("debug.log"), "DEBUG1");        // command line over both
  EXPECT_TRUE(l.get<bool>("debug.log.motion"));                // "TRUE" as the 2010 files wrote it
  EXPECT_EQ(l.origin.at("player.team"), (dir_ / "runswift.cfg").string() + ":3");
  EXPECT_EQ(l.origin.at("player.number"), (dir_ / "testbot.cfg").string() + ":2");
  EXPECT_EQ(l.origin.at("debug.log"), "command line");
  ASSERT_EQ(l.filesRead.size(), 2u);
  EXPECT_EQ(l.filesRead[0], (dir_ / "runswift.cfg").string());
}

TEST_F(OptionsTest, RobotNameFromCommandLineSelectsItsFile) {
  write("heavy.cfg", "[player]\nnumber=5\n");
  write("testbot.cfg", "[player]\nnumber=4\n");
  EXPECT_EQ(load({"--robot", "heavy"}).get<int>("player.number"), 5);
  EXPECT_EQ(load({}).get<int>("player.number"), 4);
}

TEST_F(OptionsTest, RobotNameDefaultsToHostName) {
  const auto l = load({}, "");
  EXPECT_EQ(l.robotName, options::hostName());
}

TEST_F(OptionsTest, ConfigDirFromCommandLine) {
  const fs::path other = dir_ / "other";
  fs::create_directories(other);
  std::ofstream(other / "runswift.cfg") << "player.number=9\n";
  EXPECT_EQ(load({"--config-dir", other.string()}).get<int>("player.number"), 9);
}

TEST_F(OptionsTest, LastOccurrenceInAFileWins) {
  write("runswift.cfg", "[player]\nnumber=3\nnumber=6\n");
  const auto l = load({});
  EXPECT_EQ(l.get<int>("player.number"), 6);
  EXPECT_EQ(l.origin.at("player.number"), (dir_ / "runswift.cfg").string() + ":3");
}

TEST_F(OptionsTest, AliasOnTheCommandLine) {
  EXPECT_EQ(load({"--touch", "Null"}).get<std::string>("motion.touch"), "Null");
  EXPECT_EQ(load({"--touch=Null"}).get<std::string>("motion.touch"), "Null");
}

TEST_F(OptionsTest, UnknownKeyInFileNamesFileLineAndKey) {
  write("runswift.cfg", "# comment\n[player]\nnumber=3\nnumbr=4\n");
  testsupport::expectMentions(errorOf({}), {(dir_ / "runswift.cfg").string() + ":4", "player.numbr"});
}

TEST_F(OptionsTest, MalformedValueInFileNamesFileLineAndKey) {
  write("testbot.cfg", "[player]\n\nnumber=two\n");
  testsupport::expectMentions(errorOf({}), {(dir_ / "testbot.cfg").string() + ":3", "player.number", "two"});
}

TEST_F(OptionsTest, MalformedBoolInFile) {
  write("runswift.cfg", "[debug]\nlog.motion=perhaps\n");
  testsupport::expectMentions(errorOf({}), {"runswift.cfg:2", "debug.log.motion"});
}

TEST_F(OptionsTest, LineWithoutEquals) {
  write("runswift.cfg", "[player]\nnumber 3\n");
  testsupport::expectMentions(errorOf({}), {"runswift.cfg:2", "key=value"});
}

TEST_F(OptionsTest, MalformedSectionHeader) {
  write("runswift.cfg", "[player\nnumber=3\n");
  testsupport::expectMentions(errorOf({}), {"runswift.cfg:1", "section"});
}

TEST_F(OptionsTest, UnreadableFile) {
  fs::create_directories(dir_ / "runswift.cfg");  // exists but cannot be read as a file
  testsupport::expectMentions(errorOf({}), {(dir_ / "runswift.cfg").string()});
  EXPECT_THROW(options::parseIniFile((dir_ / "missing.cfg").string()), options::Error);
}

TEST_F(OptionsTest, UnknownCommandLineOption) {
  testsupport::expectMentions(errorOf({"--player.nmber", "3"}), {"command line", "player.nmber"});
}

TEST_F(OptionsTest, MalformedCommandLineValue) {
  testsupport::expectMentions(errorOf({"--player.number", "x"}), {"command line", "player.number"});
}

TEST_F(OptionsTest, FileErrorsAreCheckedEvenWhenCommandLineSetsTheKey) {
  write("runswift.cfg", "[player]\nnumbr=4\n");
  EXPECT_FALSE(errorOf({"--player.number", "3"}).empty());
}

// The readers the subsystems' *Config(vm) functions share.
TEST(OptionValues, AbsentKeyGivesTheFallbackAndAWrongTypeNamesTheKey) {
  po::variables_map vm;
  vm.emplace("a.int", po::variable_value(boost::any(7), false));
  vm.emplace("a.text", po::variable_value(boost::any(std::string("12")), false));
  vm.emplace("a.bad", po::variable_value(boost::any(std::string("12x")), false));
  EXPECT_EQ(options::valueOr(vm, "a.int", 3), 7);
  EXPECT_EQ(options::valueOr(vm, "a.missing", 3), 3);
  try {
    (void)options::valueOr(vm, "a.text", 3);
    FAIL() << "a string read as an int";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("a.text"), std::string::npos) << e.what();
  }
  EXPECT_EQ(options::integerOr(vm, "a.int", 0), 7);
  EXPECT_EQ(options::integerOr(vm, "a.text", 0), 12);
  EXPECT_EQ(options::integerOr(vm, "a.missing", 5), 5);
  EXPECT_THROW((void)options::integerOr(vm, "a.bad", 0), std::invalid_argument);
  EXPECT_EQ(options::inRange(5, 1, 5, "k"), 5);
  try {
    (void)options::inRange(6, 1, 5, "player.number");
    FAIL() << "6 accepted in 1..5";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "player.number: 6 is outside 1..5");
  }
}

// Issue 20: Boost guesses "--player.num" means player.number (allow_guessing); a typo must be
// refused, never silently set another key. The same for the tools' command lines.
TEST_F(OptionsTest, AbbreviationsAreRefusedNotGuessed) {
  testsupport::expectMentions(errorOf({"--player.num", "3"}), {"player.num"});
  EXPECT_FALSE(errorOf({"--motion.tou", "Null"}).empty());
  EXPECT_EQ(load({"--player.number", "3"}).get<int>("player.number"), 3);

  po::options_description tool("tool");
  tool.add_options()("help", "")("count", po::value<int>()->default_value(1), "");
  const char* abbreviated[] = {"tool", "--cou", "3"};
  po::variables_map vm;
  EXPECT_EQ(options::parseToolCommandLine("tool", 3, abbreviated, tool, vm), std::optional<int>(2));
  const char* whole[] = {"tool", "--count", "3"};
  po::variables_map vm2;
  EXPECT_EQ(options::parseToolCommandLine("tool", 3, whole, tool, vm2), std::nullopt);
  EXPECT_EQ(vm2["count"].as<int>(), 3);
}

// Issue 20: a --config-dir that is not there was silently ignored (the robot ran on defaults).
TEST_F(OptionsTest, AnExplicitConfigDirMustExistAndAMissingDefaultOneIsSaid) {
  const std::string missing = (dir_ / "nowhere").string();
  std::string e = errorOf({"--config-dir", missing});
  EXPECT_NE(e.find("--config-dir " + missing + ": no such directory"), std::string::npos) << e;
  write("afile", "x");
  testsupport::expectMentions(errorOf({"--config-dir", (dir_ / "afile").string()}), {"not a directory"});
  testsupport::expectMentions(errorOf({"--config-dir", ""}), {"--config-dir is empty"});

  EXPECT_TRUE(load({}).notes.empty()) << "the test's own directory exists";
  std::vector<const char*> argv = {"runswift"};
  options::LoadSettings s;
  s.configDir = missing;
  s.robotName = "testbot";
  const options::Loaded l = options::load(1, argv.data(), desc_, s);
  ASSERT_EQ(l.notes.size(), 1u);
  EXPECT_NE(l.notes[0].find(missing + " (the program's setting) does not exist"), std::string::npos) << l.notes[0];
}
