// The gamecontroller.*, transmitter.* and receiver.* options: the 2010 defaults (digest §3.3)
// and a clear error naming the key for every bad value.
#include <gtest/gtest.h>

#include "gamecontroller/GameControllerConfig.hpp"
#include "transmitter/TeamCommConfig.hpp"
#include "../support/ErrorText.hpp"

namespace po = boost::program_options;

namespace {

po::variables_map parse(const std::vector<std::string>& args) {
  po::options_description d;
  gc::addGameControllerOptions(d);
  teamcomm::addTeamCommOptions(d);
  d.add_options()("network.field", po::value<bool>()->default_value(false), "");
  std::vector<const char*> argv{"test"};
  for (const auto& a : args) argv.push_back(a.c_str());
  po::variables_map vm;
  po::store(po::parse_command_line(static_cast<int>(argv.size()), argv.data(), d), vm);
  po::notify(vm);
  return vm;
}

std::string gcError(const std::vector<std::string>& args) {
  return testsupport::errorText<std::invalid_argument>([&] { gc::gameControllerConfig(parse(args)); }, "no error");
}

std::string teamError(const std::vector<std::string>& args) {
  return testsupport::errorText<std::invalid_argument>([&] { teamcomm::teamCommConfig(parse(args)); }, "no error");
}

TEST(NetworkConfig, Defaults2010) {
  const auto c = gc::gameControllerConfig(parse({}));
  EXPECT_TRUE(c.connect);
  EXPECT_EQ(c.version, 7);
  EXPECT_EQ(c.port, 3838);
  EXPECT_EQ(c.effectiveReturnPort(), 3838);
  EXPECT_EQ(c.state, gc::GameState::Initial);
  EXPECT_EQ(c.secondaryState, gc::GamePhase::Normal);
  EXPECT_EQ(c.ourColour, gc::TeamColour::Blue);
  EXPECT_EQ(c.opponentTeam, 1);
  EXPECT_EQ(c.ourScore, 0);
  EXPECT_EQ(c.opponentScore, 0);
  EXPECT_TRUE(c.firstHalf);
  EXPECT_EQ(c.kickoffTeam, gc::TeamColour::Red);
  EXPECT_EQ(c.secsRemaining, 600);
  EXPECT_EQ(c.teamNumber, 19);
  EXPECT_EQ(c.playerNumber, 2);

  // Issue 22: a workstation's defaults stay on loopback; the robot's 2010 broadcast address
  // (192.168.0.255) is in its field.cfg (FieldConfig below).
  const auto t = teamcomm::teamCommConfig(parse({}));
  EXPECT_EQ(t.address, "127.255.255.255");
  EXPECT_FALSE(t.fieldNetwork);
  EXPECT_FALSE(c.fieldNetwork);
  EXPECT_EQ(t.port, 13371);
  EXPECT_DOUBLE_EQ(t.rateHz, 5.0);
}

// Issue 22: nothing is sent beyond loopback unless network.field says the robot is on the field.
TEST(NetworkConfig, OffLoopbackNeedsTheFieldNetwork) {
  const std::string e = teamError({"--transmitter.address=192.168.0.255"});
  EXPECT_NE(e.find("transmitter.address: 192.168.0.255 is not a loopback address"), std::string::npos) << e;
  EXPECT_NE(e.find("network.field"), std::string::npos) << e;
  EXPECT_EQ(teamError({"--transmitter.address=10.0.0.255"}).rfind("transmitter.address", 0), 0u);
  EXPECT_EQ(teamError({"--transmitter.address=127.0.0.1"}), "no error");

  const auto t = teamcomm::teamCommConfig(parse({"--transmitter.address=192.168.0.255", "--network.field=true"}));
  EXPECT_TRUE(t.fieldNetwork);
  EXPECT_EQ(t.address, "192.168.0.255");
  EXPECT_TRUE(gc::gameControllerConfig(parse({"--network.field=true"})).fieldNetwork);
}

TEST(NetworkConfig, AcceptSubnet) {
  const auto all = gc::gameControllerConfig(parse({}));
  EXPECT_EQ(all.acceptMask, 0u);  // every address, as the rules expect
  const auto one = gc::gameControllerConfig(parse({"--gamecontroller.accept=10.0.19.5"}));
  EXPECT_EQ(one.acceptAddress, 0x0A001305u);
  EXPECT_EQ(one.acceptMask, 0xFFFFFFFFu);
  const auto net = gc::gameControllerConfig(parse({"--gamecontroller.accept=10.0.19.77/24"}));
  EXPECT_EQ(net.acceptAddress, 0x0A001300u);
  EXPECT_EQ(net.acceptMask, 0xFFFFFF00u);
  for (const char* bad : {"--gamecontroller.accept=10.0.19/24", "--gamecontroller.accept=10.0.0.1/33",
                          "--gamecontroller.accept=10.0.0.1/", "--gamecontroller.accept=10.0.0.1/x"})
    EXPECT_EQ(gcError({bad}).rfind("gamecontroller.accept", 0), 0u) << bad << ": " << gcError({bad});
}

TEST(NetworkConfig, Version18) {
  const auto c = gc::gameControllerConfig(
      parse({"--gamecontroller.version=18", "--gamecontroller.ourcolour=black"}));
  EXPECT_EQ(c.version, 18);
  EXPECT_EQ(c.effectiveReturnPort(), 3939);
  EXPECT_EQ(c.ourColour, gc::TeamColour::Black);
  const auto f = gc::fallbackGameInfo(c);
  EXPECT_EQ(f.ourGoalColour, gc::GoalColour::None);
  EXPECT_EQ(f.kickoff, gc::Kickoff::Them);
}

TEST(NetworkConfig, ErrorsNameTheKey) {
  EXPECT_NE(gcError({"--gamecontroller.version=9"}).find("gamecontroller.version"), std::string::npos);
  EXPECT_NE(gcError({"--gamecontroller.state=PLAYNG"}).find("gamecontroller.state: 'PLAYNG'"),
            std::string::npos);
  EXPECT_NE(gcError({"--gamecontroller.secondarystate=x"}).find("gamecontroller.secondarystate"),
            std::string::npos);
  EXPECT_NE(gcError({"--gamecontroller.ourcolour=pink"}).find("gamecontroller.ourcolour"),
            std::string::npos);
  EXPECT_NE(gcError({"--gamecontroller.ourcolour=black"}).find("version 7"), std::string::npos);
  EXPECT_NE(gcError({"--gamecontroller.port=0"}).find("gamecontroller.port"), std::string::npos);
  EXPECT_NE(gcError({"--gamecontroller.port=70000"}).find("gamecontroller.port"), std::string::npos);
  EXPECT_NE(gcError({"--gamecontroller.ourscore=300"}).find("gamecontroller.ourscore"), std::string::npos);
  EXPECT_NE(gcError({"--gamecontroller.statusrate=-1"}).find("gamecontroller.statusrate"), std::string::npos);
  EXPECT_NE(gcError({"--gamecontroller.timeout=5"}).find("gamecontroller.timeout"), std::string::npos);

  EXPECT_NE(teamError({"--transmitter.address=192.168.0"}).find("transmitter.address"), std::string::npos);
  EXPECT_NE(teamError({"--transmitter.port=-3"}).find("transmitter.port"), std::string::npos);
  EXPECT_NE(teamError({"--transmitter.rate=0"}).find("transmitter.rate"), std::string::npos);
  EXPECT_NE(teamError({"--receiver.players=1"}).find("player.number"), std::string::npos);
  EXPECT_NE(teamError({"--receiver.players=30"}).find("receiver.players"), std::string::npos);
}

TEST(NetworkConfig, ReadsPlayerOptionsWhenDefined) {
  po::options_description d;
  gc::addGameControllerOptions(d);
  teamcomm::addTeamCommOptions(d);
  d.add_options()("player.number", po::value<int>()->default_value(2), "")
                 ("player.team", po::value<int>()->default_value(19), "");
  const char* argv[] = {"test", "--player.number=3", "--player.team=7"};
  po::variables_map vm;
  po::store(po::parse_command_line(3, argv, d), vm);
  EXPECT_EQ(gc::gameControllerConfig(vm).playerNumber, 3);
  EXPECT_EQ(gc::gameControllerConfig(vm).teamNumber, 7);
  EXPECT_EQ(teamcomm::teamCommConfig(vm).playerNumber, 3);
  EXPECT_EQ(teamcomm::teamCommConfig(vm).teamNumber, 7);
}

}  // namespace
