// Writes the seed corpora of the fuzz targets at build time, from the real encoders, so the
// seeds always match the current layouts: make_fuzz_seeds <output dir> [game scripts...]
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "GameModel.hpp"
#include "GameScript.hpp"
#include "Pcap.hpp"
#include "gamecontroller/GameControlV18.hpp"
#include "gamecontroller/GameControlV7.hpp"
#include "transmitter/TeamPacket.hpp"

namespace fs = std::filesystem;

namespace {

void put(const fs::path& dir, const std::string& name, const std::vector<std::uint8_t>& bytes) {
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}
void put(const fs::path& dir, const std::string& name, const std::string& text) {
  put(dir, name, std::vector<std::uint8_t>(text.begin(), text.end()));
}

teamcomm::TeamPacket teamPacket(std::uint8_t player, std::uint32_t seq) {
  teamcomm::TeamPacket p;
  p.team = 19;
  p.player = player;
  p.sequence = seq;
  p.uptimeMs = 1000 + 200 * seq;
  p.pose = {-1500.f, 300.f, 0.5f};
  p.poseVar = {1e4f, 0, 0, 1e4f, 0, 0.01f};
  p.ball = {200.f, -100.f};
  p.ballVar = {2500.f, 0, 2500.f};
  p.ballRr = {1800.f, -0.3f};
  p.ballRrVar = {900.f, 0, 0.001f};
  p.ballAgeMs = 120;
  p.action = 2;
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: make_fuzz_seeds <output dir> [game scripts...]\n";
    return 2;
  }
  const fs::path out = argv[1];

  gcsim::GameModel game;
  game.state = gc::GameState::Playing;
  game.teams[0].score = 2;
  game.teams[0].players[1] = gcsim::PlayerModel{2, 30, true};
  put(out / "gc_v7", "playing", game.encode(7));
  put(out / "gc_v7", "return_penalise", gc::v7::encodeReturn({19, 2, gc::v7::kManualPenalise}));
  put(out / "gc_v18", "playing", game.encode(18));
  gc::v18::ReturnData status;
  status.playerNum = 2;
  status.teamNum = 19;
  status.pose = {100.f, -200.f, 1.f};
  status.ballAge = 0.5f;
  status.ball = {300.f, 50.f};
  put(out / "gc_v18", "status", gc::v18::encodeReturn(status));

  std::vector<std::uint8_t> stream;  // length-prefixed datagrams for fuzz_team_packet
  for (std::uint32_t seq = 0; seq < 4; ++seq) {
    const auto b = teamcomm::encode(teamPacket(static_cast<std::uint8_t>(1 + seq % 3), seq));
    if (seq == 0) put(out / "team_packet", "single", b);
    stream.push_back(static_cast<std::uint8_t>(b.size()));
    stream.insert(stream.end(), b.begin(), b.end());
  }
  put(out / "team_packet", "stream", stream);

  std::vector<pcap::UdpDatagram> datagrams;
  for (int i = 0; i < 3; ++i) {
    pcap::UdpDatagram d;
    d.timestampUs = 1'700'000'000'000'000 + i * 500'000;
    d.srcAddress = 0xC0A80001;
    d.dstAddress = 0xC0A800FF;
    d.srcPort = 40000;
    d.dstPort = 3838;
    d.payload = game.encode(i == 2 ? 18 : 7);
    datagrams.push_back(d);
  }
  put(out / "pcap", "three", pcap::write(datagrams));

  put(out / "game_script", "basic",
      "teams 19 1\nplayers 3\nstate READY\nat 1 state SET\nat 2 state PLAYING\n"
      "penalise 19 2 PLAYER_PUSHING 30\nwait 1\ngoal 1\nkickoff 19\nsetplay KICK_IN 1\n"
      "colour 1 RED\nsecondary PENALTYSHOOT\nhalf second\nsecs 300\nunpenalise 19 2\nend\n");
  for (int i = 2; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    if (!in) {
      std::cerr << "make_fuzz_seeds: cannot read " << argv[i] << "\n";
      return 1;
    }
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    put(out / "game_script", fs::path(argv[i]).filename().string(), text);
  }
  put(out / "selfcheck", "crash", std::string("RGme"));
  return 0;
}
