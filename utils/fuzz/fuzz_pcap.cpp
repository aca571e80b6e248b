// libFuzzer target: the pcap capture reader of gc_listener. Properties: no crash; the UDP
// datagrams of an accepted capture survive writing them out again and reading that back.
#include <cstddef>
#include <cstdint>
#include <span>

#include "FuzzCheck.hpp"
#include "Pcap.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto c = pcap::parse(std::span<const std::uint8_t>(data, size));
  if (!c) return 0;
  FUZZ_CHECK(c->datagrams.size() + c->skipped == c->frames);
  const auto file = pcap::write(c->datagrams);
  auto back = pcap::parse(file);
  FUZZ_CHECK(back.ok() && back->datagrams.size() == c->datagrams.size());
  for (std::size_t i = 0; i < c->datagrams.size(); ++i) {
    const auto& a = c->datagrams[i];
    const auto& b = back->datagrams[i];
    FUZZ_CHECK(a.payload == b.payload && a.srcAddress == b.srcAddress && a.dstAddress == b.dstAddress &&
               a.srcPort == b.srcPort && a.dstPort == b.dstPort);
  }
  return 0;
}
