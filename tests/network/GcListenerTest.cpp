// gc_listener as a program: reads a capture of GameController traffic and prints one JSON line
// per datagram, decoded or with the reason it is rejected; bad command lines fail with a message.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>

#include <thread>

#include "GameControllerSender.hpp"
#include "GameModel.hpp"
#include "NetTestUtil.hpp"
#include "Pcap.hpp"
#include "gamecontroller/GameControlV7.hpp"

namespace {

struct Result {
  int status;
  std::string out;
};

Result run(const std::string& args, const char* program = GC_LISTENER) {
  const std::string cmd = std::string(program) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), p)) out += buf.data();
  const int status = pclose(p);
  return {WEXITSTATUS(status), out};
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos < s.size()) {
    const std::size_t nl = s.find('\n', pos);
    out.push_back(s.substr(pos, nl - pos));
    if (nl == std::string::npos) break;
    pos = nl + 1;
  }
  return out;
}

TEST(GcListener, PrintsEachDatagramOfACapture) {
  gcsim::GameModel game;
  game.state = gc::GameState::Set;
  game.teams[0].players[1] = gcsim::PlayerModel{2, 10, true};
  auto bad = game.encode(7);
  bad[3] = 'X';
  std::vector<pcap::UdpDatagram> ds;
  auto add = [&](std::vector<std::uint8_t> payload, std::uint16_t port) {
    pcap::UdpDatagram d;
    d.timestampUs = 1'000'000 * static_cast<std::int64_t>(ds.size() + 1);
    d.srcAddress = 0xC0A80001;
    d.dstAddress = 0xC0A800FF;
    d.srcPort = 50000;
    d.dstPort = port;
    d.payload = std::move(payload);
    ds.push_back(d);
  };
  add(game.encode(7), 3838);
  add(game.encode(18), 3838);
  add(bad, 3838);
  add(gc::v7::encodeReturn({19, 2, gc::v7::kManualPenalise}), 3838);
  add(game.encode(7), 13371);  // another port: not shown
  const std::string path = ::testing::TempDir() + "gc_listener_" + std::to_string(getpid()) + ".pcap";
  {
    const auto bytes = pcap::write(ds);
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                static_cast<std::streamsize>(bytes.size()));
  }
  const Result r = run("--pcap " + path + " --team 19 --player 2");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto l = lines(r.out);
  ASSERT_GE(l.size(), 5u) << r.out;
  EXPECT_EQ(l[0].rfind("{\"time_us\":1000000,\"from\":\"192.168.0.1:50000\",\"length\":116,\"version\":7,", 0), 0u)
      << l[0];
  EXPECT_NE(l[0].find("\"stateName\":\"SET\""), std::string::npos);
  EXPECT_NE(l[0].find("\"ours\":{\"source\":\"GAMECONTROLLER\",\"state\":\"SET\""), std::string::npos);
  EXPECT_NE(l[0].find("\"penalised\":true,\"penalty\":2,\"penaltyName\":\"PLAYER_PUSHING\""),
            std::string::npos);
  EXPECT_NE(l[1].find("\"length\":118,\"version\":18,"), std::string::npos) << l[1];
  EXPECT_NE(l[2].find("\"rejected\":\"wrong_header\"}"), std::string::npos) << l[2];
  EXPECT_NE(l[3].find("\"return\":{\"version\":1,\"team\":19,\"player\":2,\"message\":0,"
                      "\"messageName\":\"MANUAL_PENALISE\"}"),
            std::string::npos)
      << l[3];
  EXPECT_NE(l[4].find("4 datagrams to port 3838 of 5 frames"), std::string::npos) << l[4];

  const Result other = run("--pcap " + path + " --team 33");
  EXPECT_NE(lines(other.out)[0].find("\"rejected\":\"not_our_team\""), std::string::npos);
  const Result v18only = run("--pcap " + path + " --version 18");
  EXPECT_NE(lines(v18only.out)[0].find("\"rejected\":\"wrong_version\""), std::string::npos);
  std::remove(path.c_str());
}

TEST(GcListener, BadCommandLinesFail) {
  Result r = run("--version 9");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("--version must be 7, 18 or auto, not '9'"), std::string::npos) << r.out;
  r = run("--pcap /nonexistent.pcap");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("/nonexistent.pcap: cannot open"), std::string::npos);
  const std::string junk = ::testing::TempDir() + "junk_" + std::to_string(getpid()) + ".pcap";
  std::ofstream(junk) << "this is not a capture file at all";
  r = run("--pcap " + junk);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("unknown magic number"), std::string::npos) << r.out;
  std::remove(junk.c_str());
}

TEST(GcListener, ListensLive) {
  const std::uint16_t port = nettest::freeUdpPort();
  gcsim::SenderOptions o;
  o.address = "127.0.0.1";
  o.port = port;
  o.returnPort = nettest::freeUdpPort();
  o.bindAddress = "127.0.0.1";
  o.rateHz = 20;
  gcsim::GameControllerSender sender(o, gcsim::parseGameScript("teams 19 1\nstate READY\nat 30 end\n", "t"));
  std::atomic<bool> stop{false};
  std::thread t([&] { sender.run(stop); });
  const Result r = run("--bind 127.0.0.1 --port " + std::to_string(port) + " --count 3 --timeout 10");
  stop = true;
  t.join();
  ASSERT_EQ(r.status, 0) << r.out;
  const auto l = lines(r.out);
  ASSERT_EQ(l.size(), 3u) << r.out;
  for (const auto& line : l) {
    EXPECT_NE(line.find("\"from\":\"127.0.0.1:" + std::to_string(o.returnPort) + "\""), std::string::npos) << line;
    EXPECT_NE(line.find("\"stateName\":\"READY\""), std::string::npos) << line;
  }
}

TEST(GcSender, RunsAScriptAndRejectsBadOnes) {
  const std::string dir = ::testing::TempDir();
  const std::string good = dir + "good_" + std::to_string(getpid()) + ".gcs";
  const std::string bad = dir + "bad_" + std::to_string(getpid()) + ".gcs";
  std::ofstream(good) << "teams 19 1\nstate READY\nat 0.2 state PLAYING\ngoal 1\nend\n";
  std::ofstream(bad) << "teams 19 1\n\nat 1 state PLAYNG\n";
  const std::string ports = " --address 127.0.0.1 --port " + std::to_string(nettest::freeUdpPort()) +
                            " --return-port " + std::to_string(nettest::freeUdpPort()) + " --bind 127.0.0.1";
  Result r = run("--script " + good + ports, GC_SENDER);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("\"line\":3,\"command\":\"state PLAYING\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"command\":\"end\""), std::string::npos) << r.out;
  r = run("--script " + bad + ports, GC_SENDER);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find(bad + ":3: unknown state 'PLAYNG'"), std::string::npos) << r.out;
  r = run("--script " + good + ports + " --version 12", GC_SENDER);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("version 12 is not 7 or 18"), std::string::npos) << r.out;
  std::remove(good.c_str());
  std::remove(bad.c_str());
}

}  // namespace
