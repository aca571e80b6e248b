// Not a parser: proves the fuzz harness fails its test on a sanitizer report. It reads one byte
// past a heap buffer when the input starts with "RGme"; its ctest is marked WILL_FAIL.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size >= 4 && std::memcmp(data, "RGme", 4) == 0) {
    std::vector<std::uint8_t> copy(data, data + 4);
    volatile std::uint8_t past = copy.data()[4];  // heap-buffer-overflow, on purpose
    (void)past;
  }
  return 0;
}
