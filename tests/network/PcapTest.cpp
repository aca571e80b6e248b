// gc_listener's capture reader against a hand-written capture file, and its errors.
#include <gtest/gtest.h>

#include "Pcap.hpp"

namespace {

using Bytes = std::vector<std::uint8_t>;

// One Ethernet frame: 192.168.0.10:40000 -> 192.168.0.255:3838, payload "RGme".
const Bytes kFile = {
    0xD4, 0xC3, 0xB2, 0xA1,  // magic (little-endian file)
    0x02, 0x00, 0x04, 0x00,  // version 2.4
    0, 0, 0, 0,  0, 0, 0, 0,  // thiszone, sigfigs
    0xFF, 0xFF, 0x00, 0x00,  // snaplen 65535
    0x01, 0x00, 0x00, 0x00,  // LINKTYPE_ETHERNET
    // record header
    0x10, 0x00, 0x00, 0x00,  // 16 s
    0x20, 0xA1, 0x07, 0x00,  // 500000 us
    46, 0, 0, 0,  46, 0, 0, 0,  // 14 + 20 + 8 + 4 bytes captured / on the wire
    // Ethernet
    0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF,  0x00, 0x11, 0x22, 0x33, 0x44, 0x55,  0x08, 0x00,
    // IPv4
    0x45, 0x00, 0x00, 32,  0x00, 0x00, 0x40, 0x00,  64, 17, 0x00, 0x00,
    192, 168, 0, 10,  192, 168, 0, 255,
    // UDP
    0x9C, 0x40, 0x0E, 0xFE,  0x00, 12, 0x00, 0x00,
    'R', 'G', 'm', 'e',
};

TEST(Pcap, ReadsAHandWrittenCapture) {
  auto c = pcap::parse(kFile);
  ASSERT_TRUE(c.ok()) << c.rejection();
  EXPECT_EQ(c->linkType, 1u);
  EXPECT_EQ(c->frames, 1u);
  ASSERT_EQ(c->datagrams.size(), 1u);
  const auto& d = c->datagrams[0];
  EXPECT_EQ(d.timestampUs, 16'500'000);
  EXPECT_EQ(d.srcAddress, 0xC0A8000Au);
  EXPECT_EQ(d.dstAddress, 0xC0A800FFu);
  EXPECT_EQ(d.srcPort, 40000);
  EXPECT_EQ(d.dstPort, 3838);
  EXPECT_EQ(d.payload, (Bytes{'R', 'G', 'm', 'e'}));
}

TEST(Pcap, WriterRoundTrips) {
  auto c = pcap::parse(kFile);
  ASSERT_TRUE(c.ok());
  const Bytes again = pcap::write(c->datagrams);
  auto back = pcap::parse(again);
  ASSERT_TRUE(back.ok());
  ASSERT_EQ(back->datagrams.size(), 1u);
  EXPECT_EQ(back->datagrams[0].payload, c->datagrams[0].payload);
  EXPECT_EQ(back->datagrams[0].timestampUs, 16'500'000);
}

TEST(Pcap, SkipsWhatIsNotUdp) {
  Bytes tcp = kFile;
  tcp[24 + 16 + 14 + 9] = 6;  // protocol TCP
  auto c = pcap::parse(tcp);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->frames, 1u);
  EXPECT_EQ(c->skipped, 1u);
  EXPECT_TRUE(c->datagrams.empty());
  Bytes fragment = kFile;
  fragment[24 + 16 + 14 + 6] = 0x20;  // more fragments
  EXPECT_TRUE(pcap::parse(fragment)->datagrams.empty());
}

TEST(Pcap, ErrorsNameTheProblem) {
  EXPECT_EQ(pcap::parse(Bytes(10, 0)).rejection(), "not a pcap file: shorter than the 24-byte header");
  Bytes ng = kFile;
  ng[0] = 0x0A;
  ng[1] = 0x0D;
  ng[2] = 0x0D;
  ng[3] = 0x0A;
  EXPECT_NE(pcap::parse(ng).rejection().find("pcapng"), std::string::npos);
  Bytes junk = kFile;
  junk[0] = 0x12;
  EXPECT_EQ(pcap::parse(junk).rejection(), "not a pcap file: unknown magic number at byte 0");
  Bytes cut(kFile.begin(), kFile.end() - 3);
  EXPECT_EQ(pcap::parse(cut).rejection(), "record at byte 24 claims 46 bytes but 43 are left");
  Bytes header(kFile.begin(), kFile.begin() + 30);
  EXPECT_EQ(pcap::parse(header).rejection(), "truncated record header at byte 24 (6 bytes left)");
}

}  // namespace
