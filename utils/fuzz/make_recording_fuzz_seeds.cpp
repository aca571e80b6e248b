// Seed corpora for fuzz_recording and fuzz_offnao_message (issue 18): a small recording of each
// record type, its cut and its damaged copies, and a stream of every client message.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "recording/RecordCodec.hpp"
#include "recording/RecordingFile.hpp"
#include "transmitter/OffNaoProtocol.hpp"

namespace {
void put(const std::filesystem::path& dir, const std::string& name, const std::vector<std::uint8_t>& b) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary)
      .write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_recording_fuzz_seeds OUTDIR\n";
    return 2;
  }
  using namespace recording;
  const std::filesystem::path out = argv[1];
  std::vector<std::uint8_t> file(kMagic, kMagic + sizeof kMagic);
  const auto add = [&](const json& j) {
    const auto f = frameRecord(encodeRecord(j));
    file.insert(file.end(), f.begin(), f.end());
  };
  add(header("seed", ""));
  TouchFrame t;
  t.timestamp = 10'000;
  add(encode(t));
  std::vector<std::uint8_t> pixels(8 * 2 * 2, 0x80);
  vision::CameraFrame c;
  c.yuyv = pixels.data();
  c.width = 8;
  c.height = 2;
  add(encode(c));
  PerceptionRecord p;
  p.detections.numPosts = 1;
  p.detections.numLinePoints = 2;
  p.localisation.numObstacles = 1;
  p.game.state = gc::GameState::Playing;
  p.team.accepted = 4;
  p.team.mates[3].present = true;
  p.team.mates[3].accepted = 4;
  p.team.mates[3].packet.player = 3;
  p.teamNowUs = 20'000;
  add(encode(p));
  put(out / "recording", "whole", file);
  put(out / "recording", "cut", {file.begin(), file.end() - 7});
  std::vector<std::uint8_t> damaged = file;
  damaged[damaged.size() / 2] ^= 0x5A;
  put(out / "recording", "damaged", damaged);

  std::vector<std::uint8_t> stream = {7};  // fuzz_offnao_message's first byte: the chunk size
  for (const json& m : {json{{"type", "ping"}},
                        json{{"type", "subscribe"}, {"parts", {"frames", "sensors", "perception"}}, {"rateHz", 5}},
                        json{{"type", "command"}, {"secret", "x"}, {"command", "record"}, {"args", {{"action", "start"}}}},
                        json{{"type", "command"}, {"secret", "x"}, {"command", "remote"},
                             {"args", {{"body", "walk"}, {"forward", 100}, {"left", -20}, {"turn", 0.2}, {"timeoutMs", 300}}}},
                        json{{"type", "command"}, {"secret", "x"}, {"command", "remote"}, {"args", {{"body", "release"}}}},
                        json{{"type", "command"}, {"secret", "x"}, {"command", "camera"},
                             {"args", {{"control", "exposure"}, {"value", 40}, {"camera", "bottom"}}}},
                        json{{"type", "command"}, {"secret", "x"}, {"command", "camera"},
                             {"args", {{"control", 19}, {"value", -3}}}},
                        json{{"type", "command"}, {"secret", "x"}, {"command", "calibration"},
                             {"args", {{"cameraoffsetYtop", 1.5}, {"cameraoffsetXbottom", -0.4}, {"relative", true}}}},
                        json{{"type", "nonsense"}}}) {
    const auto f = offnao::frame(m);
    stream.insert(stream.end(), f.begin(), f.end());
  }
  put(out / "offnao", "messages", stream);
  return 0;
}
