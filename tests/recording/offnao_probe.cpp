// offnao_probe: a minimal Off-Nao client for measurements (issue 18): connects to a runswift's
// Off-Nao transmitter on loopback, subscribes to the given parts at the given rate and reports
// what arrived (messages and bytes a second, by type). Loopback only: the address is 127.0.0.1.
//   offnao_probe PORT SECONDS RATE_HZ PART...   (parts: frames sensors perception)
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <map>
#include <string>

#include "../support/OffNaoClient.hpp"
#include "transmitter/OffNaoProtocol.hpp"

namespace {
// The "type" text of a CBOR map (keys are sorted: in a frame it comes before "us" and the pixels,
// so the first 128 bytes of a large message do); "?" if it is not there.
std::string typeOf(const std::vector<std::uint8_t>& p) {
  static const std::uint8_t key[] = {0x64, 't', 'y', 'p', 'e'};
  const std::size_t end = p.size() < 65536 ? p.size() : 128;
  for (std::size_t i = 0; i + sizeof key < end; ++i) {
    if (std::memcmp(p.data() + i, key, sizeof key) != 0) continue;
    const std::size_t at = i + sizeof key;
    const std::size_t n = p[at] >= 0x60 && p[at] < 0x78 ? p[at] - 0x60u : 0;
    if (n == 0 || at + 1 + n > p.size()) return "?";
    return std::string(reinterpret_cast<const char*>(p.data() + at + 1), n);
  }
  return "?";
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: offnao_probe PORT SECONDS RATE_HZ PART...\n");
    return 2;
  }
  const int port = std::atoi(argv[1]);
  const double seconds = std::atof(argv[2]), rate = std::atof(argv[3]);
  if (port <= 0 || port > 65535 || !(seconds > 0) || !(rate >= 0)) {
    std::fprintf(stderr, "offnao_probe: bad PORT, SECONDS or RATE_HZ\n");
    return 2;
  }
  nlohmann::json parts = nlohmann::json::array();
  for (int i = 4; i < argc; ++i) parts.push_back(argv[i]);
  // Up to 10 s to connect (runswift may still be starting), then 1 s a read.
  testsupport::OffNaoClient client(static_cast<std::uint16_t>(port), 200, 1);
  if (!client.connected()) {
    std::fprintf(stderr, "offnao_probe: cannot connect to 127.0.0.1:%d\n", port);
    return 1;
  }
  if (!client.send(nlohmann::json{{"type", "subscribe"}, {"parts", parts}, {"rateHz", rate}})) return 1;
  std::map<std::string, std::pair<long, long>> byType;
  const auto t0 = std::chrono::steady_clock::now();
  double elapsed = 0;
  while ((elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()) < seconds) {
    std::vector<std::uint8_t> p;
    const auto got = client.receivePayload(p);
    if (got == testsupport::OffNaoClient::Payload::None) continue;
    if (got == testsupport::OffNaoClient::Payload::Cut) break;
    // The type without decoding the message: the probe shares the robot's cores here, and a
    // decoded frame (nlohmann reads a byte string a byte at a time) would cost more than sending it.
    auto& e = byType[typeOf(p)];
    ++e.first;
    e.second += static_cast<long>(4 + p.size());
  }
  long bytes = 0;
  for (const auto& [type, e] : byType) {
    std::printf("%-11s %6ld messages %10ld bytes: %.1f a second, %.2f MB/s\n", type.c_str(), e.first, e.second,
                e.first / elapsed, e.second / elapsed / 1e6);
    bytes += e.second;
  }
  std::printf("total %.2f MB/s over %.1f s\n", bytes / elapsed / 1e6, elapsed);
  return 0;
}
