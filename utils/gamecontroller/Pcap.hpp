// A reader for classic libpcap capture files (tcpdump -w, Wireshark "pcap"), enough to replay
// GameController and team traffic into gc_listener: IPv4/UDP over Ethernet (with 802.1Q
// tags), Linux cooked capture v1/v2, raw IP and BSD loopback. pcapng is recognised and refused
// with advice. A pure function over the file's bytes; fuzzed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gamecontroller/Parsed.hpp"

namespace pcap {

struct UdpDatagram {
  std::int64_t timestampUs = 0;  // capture time, µs since the epoch
  std::uint32_t srcAddress = 0, dstAddress = 0;  // host order
  std::uint16_t srcPort = 0, dstPort = 0;
  std::vector<std::uint8_t> payload;
};

struct Capture {
  std::uint32_t linkType = 0;
  std::size_t frames = 0;     // records in the file
  std::size_t skipped = 0;    // not IPv4/UDP, fragments, or cut short by the snap length
  std::vector<UdpDatagram> datagrams;
};

// Rejects a malformed file with a message naming the byte offset.
Parsed<Capture, std::string> parse(std::span<const std::uint8_t> file);

// Writes a capture (Ethernet link type) of UDP datagrams; the tests and tools make fixtures
// with it. Checksums are left 0 ("not computed"), which pcap readers accept.
std::vector<std::uint8_t> write(const std::vector<UdpDatagram>& datagrams);

}  // namespace pcap
