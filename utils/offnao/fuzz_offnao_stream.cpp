// libFuzzer target: Off-Nao's side of the stream (Stream.hpp), the robot -> client bytes as the
// tool reads them: the input is fed to StreamSplitter in chunks of varying size (its first byte
// picks them) and every whole payload goes to applyPayload, as MainWindow::readSocket does.
// Properties: no crash or sanitizer report; every payload is applied or counted as damaged or
// unknown; a frame that was applied holds width * height * 2 bytes; a length over the cap breaks
// the stream for good.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "FuzzCheck.hpp"
#include "Stream.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace offnao::tool;
  if (size == 0) return 0;
  const std::size_t chunk = 1 + data[0] % 64;
  StreamSplitter s;
  RobotState st;
  StreamCounts c;
  std::vector<std::uint8_t> payload;
  std::uint64_t payloads = 0, applied = 0;
  for (std::size_t at = 1; at < size; at += chunk) {
    const std::size_t n = at + chunk <= size ? chunk : size - at;
    s.feed(data + at, n);
    while (s.next(payload)) {
      FUZZ_CHECK(payload.size() <= StreamSplitter::kMaxMessage);
      ++payloads;
      applied += applyPayload(st, c, payload);
    }
    if (s.broken()) FUZZ_CHECK(s.badLength() > StreamSplitter::kMaxMessage);
  }
  FUZZ_CHECK(c.messages == payloads);
  FUZZ_CHECK(applied + c.damaged + c.unknown == payloads);
  for (const auto& f : st.frame)
    if (f) FUZZ_CHECK(f->yuyv.size() == static_cast<std::size_t>(f->width) * static_cast<std::size_t>(f->height) * 2);
  return 0;
}
