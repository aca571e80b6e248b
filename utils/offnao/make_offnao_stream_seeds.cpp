// Seeds for fuzz_offnao_stream: a few robot -> client streams as the transmitter sends them
// (hello, reply, a small camera frame, a sensor and a perception record), each file starting
// with the chunk-size byte the target reads first.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "recording/RecordCodec.hpp"
#include "transmitter/OffNaoProtocol.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_offnao_stream_seeds DIR\n");
    return 2;
  }
  using recording::json;
  const std::filesystem::path dir(argv[1]);
  std::filesystem::create_directories(dir);
  std::vector<std::uint8_t> pixels(8 * 2 * 2, 0x80);
  vision::CameraFrame f{pixels.data(), 8, 2, 1000, kinematics::Camera::Top, nullptr};
  recording::PerceptionRecord p;
  p.detections.ballSeen = true;
  p.localisation.pose.x = 100;
  const std::vector<json> messages = {
      {{"type", "hello"}, {"major", 1}, {"minor", 0}, {"robot", "seed"}, {"parts", {"frames"}}},
      {{"type", "reply"}, {"to", "subscribe"}, {"ok", true}, {"reason", ""}},
      recording::encode(f),
      recording::encode(TouchFrame{}),
      recording::encode(p),
  };
  int n = 0;
  std::vector<std::uint8_t> all = {7};
  for (const json& m : messages) {
    const auto framed = offnao::frame(m);
    std::vector<std::uint8_t> one = {static_cast<std::uint8_t>(n * 13)};
    one.insert(one.end(), framed.begin(), framed.end());
    all.insert(all.end(), framed.begin(), framed.end());
    std::ofstream(dir / ("message" + std::to_string(n++)), std::ios::binary)
        .write(reinterpret_cast<const char*>(one.data()), static_cast<std::streamsize>(one.size()));
  }
  std::ofstream(dir / "stream", std::ios::binary).write(reinterpret_cast<const char*>(all.data()), static_cast<std::streamsize>(all.size()));
  return 0;
}
