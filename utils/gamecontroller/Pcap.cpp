#include "Pcap.hpp"

#include "gamecontroller/ByteIo.hpp"

namespace pcap {
namespace {

constexpr std::uint32_t kMagicMicro = 0xa1b2c3d4;
constexpr std::uint32_t kMagicNano = 0xa1b23c4d;
constexpr std::uint32_t kPcapngMagic = 0x0a0d0d0a;
constexpr std::uint32_t kMaxRecord = 256 * 1024;  // larger than any snap length tcpdump uses

constexpr std::uint32_t kLinkNull = 0, kLinkEthernet = 1, kLinkRaw = 101, kLinkSll = 113,
                        kLinkIpv4 = 228, kLinkSll2 = 276;

std::uint32_t swap32(std::uint32_t v) {
  return (v >> 24) | ((v >> 8) & 0xFF00) | ((v << 8) & 0xFF0000) | (v << 24);
}
std::uint16_t be16(std::span<const std::uint8_t> b, std::size_t at) {
  return static_cast<std::uint16_t>((b[at] << 8) | b[at + 1]);
}
std::uint32_t be32(std::span<const std::uint8_t> b, std::size_t at) {
  return (std::uint32_t{b[at]} << 24) | (std::uint32_t{b[at + 1]} << 16) |
         (std::uint32_t{b[at + 2]} << 8) | b[at + 3];
}

std::string at(std::size_t offset) { return " at byte " + std::to_string(offset); }

// Where the IPv4 header starts in a frame, or npos if the frame carries something else.
constexpr std::size_t npos = static_cast<std::size_t>(-1);
std::size_t ipv4Offset(std::uint32_t link, std::span<const std::uint8_t> f) {
  switch (link) {
    case kLinkEthernet: {
      std::size_t off = 12;
      if (f.size() < off + 2) return npos;
      std::uint16_t type = be16(f, off);
      while (type == 0x8100 || type == 0x88A8) {  // 802.1Q / 802.1ad VLAN tags
        off += 4;
        if (f.size() < off + 2) return npos;
        type = be16(f, off);
      }
      return type == 0x0800 ? off + 2 : npos;
    }
    case kLinkSll:
      return f.size() >= 16 && be16(f, 14) == 0x0800 ? 16 : npos;
    case kLinkSll2:
      return f.size() >= 20 && be16(f, 0) == 0x0800 ? 20 : npos;
    case kLinkRaw:
    case kLinkIpv4:
      return 0;
    case kLinkNull: {  // the address family in the capturing host's byte order; AF_INET is 2
      if (f.size() < 4) return npos;
      const std::uint32_t le = f[0] | (f[1] << 8) | (f[2] << 16) | (std::uint32_t{f[3]} << 24);
      return (le == 2 || swap32(le) == 2) ? 4 : npos;
    }
    default:
      return npos;
  }
}

// The UDP datagram in a frame, if it holds a whole, unfragmented IPv4/UDP datagram.
bool extract(std::uint32_t link, std::span<const std::uint8_t> f, UdpDatagram& out) {
  const std::size_t ip = ipv4Offset(link, f);
  if (ip == npos || f.size() < ip + 20) return false;
  const std::uint8_t vihl = f[ip];
  const std::size_t ihl = static_cast<std::size_t>(vihl & 0x0F) * 4;
  if ((vihl >> 4) != 4 || ihl < 20 || f.size() < ip + ihl) return false;
  const std::size_t total = be16(f, ip + 2);
  if (total < ihl + 8 || f.size() < ip + total) return false;  // cut short by the snap length
  if ((be16(f, ip + 6) & 0x3FFF) != 0) return false;           // a fragment (MF or offset)
  if (f[ip + 9] != 17) return false;                           // not UDP
  const std::size_t udp = ip + ihl;
  const std::size_t udpLength = be16(f, udp + 4);
  if (udpLength < 8 || udp + udpLength > ip + total) return false;
  out.srcAddress = be32(f, ip + 12);
  out.dstAddress = be32(f, ip + 16);
  out.srcPort = be16(f, udp);
  out.dstPort = be16(f, udp + 2);
  out.payload.assign(f.begin() + static_cast<long>(udp + 8),
                     f.begin() + static_cast<long>(udp + udpLength));
  return true;
}

}  // namespace

Parsed<Capture, std::string> parse(std::span<const std::uint8_t> file) {
  if (file.size() < 24) return std::string("not a pcap file: shorter than the 24-byte header");
  bytes::Reader header(file);
  const std::uint32_t magic = header.u32();
  bool swapped = false, nano = false;
  if (magic == kMagicMicro) {
  } else if (magic == kMagicNano) {
    nano = true;
  } else if (swap32(magic) == kMagicMicro) {
    swapped = true;
  } else if (swap32(magic) == kMagicNano) {
    swapped = nano = true;
  } else if (magic == kPcapngMagic) {
    return std::string("pcapng is not supported; convert it with 'editcap -F pcap in out'");
  } else {
    return std::string("not a pcap file: unknown magic number") + at(0);
  }
  auto rd32 = [swapped](bytes::Reader& r) { return swapped ? swap32(r.u32()) : r.u32(); };
  header.skip(2 + 2 + 4 + 4);  // version, thiszone, sigfigs
  rd32(header);                // snap length
  Capture c;
  c.linkType = rd32(header) & 0x0FFFFFFF;  // the top bits may carry FCS information

  std::size_t offset = 24;
  while (offset < file.size()) {
    if (file.size() - offset < 16)
      return "truncated record header" + at(offset) + " (" + std::to_string(file.size() - offset) +
             " bytes left)";
    bytes::Reader r(file.subspan(offset, 16));
    const std::uint32_t sec = rd32(r), frac = rd32(r), incl = rd32(r);
    if (incl > kMaxRecord)
      return "record" + at(offset) + " claims " + std::to_string(incl) + " bytes";
    if (file.size() - offset - 16 < incl)
      return "record" + at(offset) + " claims " + std::to_string(incl) + " bytes but " +
             std::to_string(file.size() - offset - 16) + " are left";
    const auto frame = file.subspan(offset + 16, incl);
    ++c.frames;
    UdpDatagram d;
    if (extract(c.linkType, frame, d)) {
      d.timestampUs = static_cast<std::int64_t>(sec) * 1'000'000 + (nano ? frac / 1000 : frac);
      c.datagrams.push_back(std::move(d));
    } else {
      ++c.skipped;
    }
    offset += 16 + incl;
  }
  return c;
}

std::vector<std::uint8_t> write(const std::vector<UdpDatagram>& datagrams) {
  bytes::Writer w;
  w.u32(kMagicMicro);
  w.u16(2);
  w.u16(4);
  w.u32(0);
  w.u32(0);
  w.u32(65535);
  w.u32(kLinkEthernet);
  for (const UdpDatagram& d : datagrams) {
    const std::size_t udpLength = 8 + d.payload.size();
    const std::size_t ipLength = 20 + udpLength;
    const std::size_t frameLength = 14 + ipLength;
    w.u32(static_cast<std::uint32_t>(d.timestampUs / 1'000'000));
    w.u32(static_cast<std::uint32_t>(d.timestampUs % 1'000'000));
    w.u32(static_cast<std::uint32_t>(frameLength));
    w.u32(static_cast<std::uint32_t>(frameLength));
    // Network byte order from here on: write big-endian fields byte by byte.
    auto be16w = [&w](std::size_t v) {
      w.u8(static_cast<std::uint8_t>((v >> 8) & 0xFF));
      w.u8(static_cast<std::uint8_t>(v & 0xFF));
    };
    auto be32w = [&](std::uint32_t v) {
      be16w(v >> 16);
      be16w(v & 0xFFFF);
    };
    w.zeros(12);  // MAC addresses
    be16w(0x0800);
    w.u8(0x45);
    w.u8(0);
    be16w(ipLength);
    be16w(0);       // identification
    be16w(0x4000);  // don't fragment
    w.u8(64);
    w.u8(17);
    be16w(0);  // header checksum not computed
    be32w(d.srcAddress);
    be32w(d.dstAddress);
    be16w(d.srcPort);
    be16w(d.dstPort);
    be16w(udpLength);
    be16w(0);
    for (std::uint8_t b : d.payload) w.u8(b);
  }
  return w.take();
}

}  // namespace pcap
