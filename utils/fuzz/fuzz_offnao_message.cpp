// libFuzzer target: the Off-Nao stream's client side as the robot reads it (robot/transmitter/
// OffNaoProtocol.hpp): the input is a TCP byte stream, fed to the MessageSplitter in chunks of
// varying size (its first byte picks them); every whole message goes to parseClientMessage.
// Properties: no crash or sanitizer report; a message is accepted or refused with a reason;
// an accepted subscription has known parts and a rate in 0..30; a command's args go through the
// remote, camera and calibration parsers, which accept only what is within their limits or say why not; a
// length over the limit breaks the stream for good.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "FuzzCheck.hpp"
#include "transmitter/OffNaoProtocol.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace offnao;
  if (size == 0) return 0;
  const std::size_t chunk = 1 + data[0] % 64;
  MessageSplitter s;
  std::vector<std::uint8_t> payload;
  for (std::size_t at = 1; at < size; at += chunk) {
    const std::size_t n = at + chunk <= size ? chunk : size - at;
    s.feed(data + at, n);
    while (s.next(payload)) {
      FUZZ_CHECK(payload.size() <= kMaxClientMessage);
      const Parsed p = parseClientMessage(payload.data(), payload.size());
      if (!p.ok) {
        FUZZ_CHECK(static_cast<std::size_t>(p.rejection) < kRejectionCount);
        continue;
      }
      if (const auto* sub = std::get_if<Subscribe>(&p.message)) {
        FUZZ_CHECK((sub->parts & ~kAllParts) == 0);
        FUZZ_CHECK(sub->rateHz >= 0 && sub->rateHz <= 30);
      }
      if (const auto* cmd = std::get_if<Command>(&p.message)) {
        // Every command's args through both parsers, whatever its name: a hostile map either
        // way. What they accept is inside the limits README.md gives.
        std::string why;
        if (const auto r = parseRemoteArgs(cmd->args, &why)) {
          FUZZ_CHECK(r->release || (r->body.forward >= -kRemoteMaxMm && r->body.forward <= kRemoteMaxMm &&
                                    r->body.left >= -kRemoteMaxMm && r->body.left <= kRemoteMaxMm &&
                                    r->body.turn >= -kRemoteMaxTurn && r->body.turn <= kRemoteMaxTurn &&
                                    r->body.power >= 0 && r->body.power <= 1 && r->holdMs >= kRemoteMinHoldMs &&
                                    r->holdMs <= kRemoteMaxHoldMs));
        } else {
          FUZZ_CHECK(!why.empty());
        }
        why.clear();
        if (!parseCameraArgs(cmd->args, &why)) FUZZ_CHECK(!why.empty());
        why.clear();
        if (const auto c = parseCalibrationArgs(cmd->args, &why)) {
          bool any = false;
          for (const auto& o : c->offsetDeg) {
            any |= o.has_value();
            if (o) FUZZ_CHECK(std::isfinite(*o) && *o >= -kCalibrationMaxDeg && *o <= kCalibrationMaxDeg);
          }
          FUZZ_CHECK(any);
        } else {
          FUZZ_CHECK(!why.empty());
        }
      }
    }
    if (s.broken()) {
      FUZZ_CHECK(s.badLength() > kMaxClientMessage);
      s.feed(data, size);
      FUZZ_CHECK(!s.next(payload));  // broken for good
      break;
    }
  }
  return 0;
}
