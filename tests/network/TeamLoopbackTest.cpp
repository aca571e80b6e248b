// Team communication through real sockets on loopback (§3.4.2): the transmitter and receiver
// modules with a relay between them that loses, duplicates, reorders and delays packets; and
// several robots sharing one broadcast address, each ignoring its own packets and the other
// team's.
#include <gtest/gtest.h>

#include <atomic>
#include <deque>
#include <mutex>
#include <thread>

#include "NetTestUtil.hpp"
#include "receiver/TeamReceiver.hpp"
#include "transmitter/TeamTransmitter.hpp"

namespace {

using nettest::freeUdpPort;
using nettest::waitFor;
using teamcomm::Rejection;

template <typename M>
class ModuleThread {
 public:
  template <typename Make>
  explicit ModuleThread(Make make) {
    thread_ = std::thread([this, make] {
      std::unique_ptr<M> m = make();
      ready_ = true;
      while (!stop_) m->tick();
    });
    while (!ready_) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ~ModuleThread() { stop(); }
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

 private:
  std::atomic<bool> stop_{false}, ready_{false};
  std::thread thread_;
};

// Forwards datagrams from one loopback port to another, impairing them by sequence number:
// seq % 10 == 3 lost, == 5 duplicated, == 7 held back until after the next one (reordered),
// seq == lastSeq delayed by delayUs, anything after lastSeq lost (the sender falls silent).
class ImpairingRelay {
 public:
  ImpairingRelay(std::uint16_t in, std::uint16_t out, std::uint32_t lastSeq, rstime::Microseconds delayUs)
      : out_(out), lastSeq_(lastSeq), delayUs_(delayUs) {
    net::UdpSocket::Options o;
    o.bindAddress = "127.0.0.1";
    o.port = in;
    socket_ = std::make_unique<net::UdpSocket>(o);
    thread_ = std::thread([this] { run(); });
  }
  ~ImpairingRelay() {
    stop_ = true;
    thread_.join();
  }
  std::uint32_t highestSeen() const { return highest_.load(); }
  bool delayedSent() const { return delayedSent_.load(); }

 private:
  void send(const std::vector<std::uint8_t>& b) { socket_->sendTo(b, nettest::kLoopback, out_); }
  void run() {
    std::optional<std::vector<std::uint8_t>> held, delayed;
    rstime::Microseconds releaseUs = 0;
    while (!stop_) {
      if (delayed && rstime::nowUs() >= releaseUs) {
        send(*delayed);
        delayed.reset();
        delayedSent_ = true;
      }
      auto d = socket_->receive(5'000);
      if (!d) continue;
      auto p = teamcomm::decode(d->bytes);
      if (!p) continue;
      const std::uint32_t seq = p->sequence;
      highest_ = std::max(highest_.load(), seq);
      if (seq > lastSeq_) continue;
      if (seq == lastSeq_) {
        delayed = d->bytes;
        releaseUs = rstime::nowUs() + delayUs_;
        continue;
      }
      switch (seq % 10) {
        case 3: break;  // lost
        case 5:
          send(d->bytes);
          send(d->bytes);
          break;
        case 7: held = d->bytes; break;
        default:
          send(d->bytes);
          if (held) {
            send(*held);
            held.reset();
          }
      }
    }
  }

  std::unique_ptr<net::UdpSocket> socket_;
  std::uint16_t out_;
  std::uint32_t lastSeq_;
  rstime::Microseconds delayUs_;
  std::atomic<bool> stop_{false}, delayedSent_{false};
  std::atomic<std::uint32_t> highest_{0};
  std::thread thread_;
};

teamcomm::TeamCommConfig robot(std::uint8_t player, std::uint16_t port, const std::string& address) {
  teamcomm::TeamCommConfig c;
  c.address = address;
  c.port = port;
  c.rateHz = 50;  // ten times the game rate, so the test takes a second, not ten
  c.bindAddress = address;
  c.players = 3;
  c.teamNumber = 19;
  c.playerNumber = player;
  c.timeoutUs = 1'000'000;
  return c;
}

TEST(TeamLoopback, LostDuplicatedReorderedAndDelayedPackets) {
  const std::uint16_t relayPort = freeUdpPort(), rxPort = freeUdpPort();
  constexpr std::uint32_t kLast = 49;
  ImpairingRelay relay(relayPort, rxPort, kLast, 1'500'000);

  Section<OwnState> own("own");
  OwnState me;
  me.pose.x = 1234;
  me.ballSeenUs = rstime::nowUs();
  own.write(me);
  Section<teamcomm::TeamData> team("team");
  ModuleThread<teamcomm::TeamReceiver> receiver([&] {
    return std::make_unique<teamcomm::TeamReceiver>(robot(2, rxPort, "127.0.0.1"), team);
  });
  {
    auto tx = robot(1, relayPort, "127.0.0.1");
    ModuleThread<teamcomm::TeamTransmitter> transmitter(
        [&] { return std::make_unique<teamcomm::TeamTransmitter>(tx, own, nullptr); });
    ASSERT_TRUE(waitFor([&] { return team.read().mates[1].present; }, 3000));
    EXPECT_FLOAT_EQ(team.read().mates[1].packet.pose[0], 1234.f);
    ASSERT_TRUE(waitFor([&] { return relay.highestSeen() > kLast; }, 5000));
  }
  // The team-mate fell silent after packet 48; the delayed packet 49 arrives 1.5 s later, when
  // its data is older than receiver.timeout.
  ASSERT_TRUE(waitFor([&] { return relay.delayedSent(); }, 4000));
  ASSERT_TRUE(waitFor([&] { return team.read().droppedCount(Rejection::Late) == 1; }, 1000));

  const teamcomm::TeamData d = team.read();
  const teamcomm::Teammate& m = d.mates[1];
  EXPECT_FALSE(m.present);              // aged out
  EXPECT_EQ(m.packet.sequence, 48u);    // the newest usable packet
  EXPECT_EQ(m.accepted, 39u);           // 49 sent in time, 5 lost, 5 overtaken
  EXPECT_EQ(m.duplicates, 5u);          // 5, 15, 25, 35, 45
  EXPECT_EQ(m.old, 5u);                 // 7, 17, 27, 37, 47 arrived after their successors
  EXPECT_EQ(m.lost, 10u);               // the 5 lost and the 5 overtaken
  EXPECT_EQ(m.late, 1u);
  EXPECT_EQ(d.accepted, 39u);
  EXPECT_EQ(d.droppedCount(Rejection::Duplicate), 5u);
  EXPECT_EQ(d.droppedCount(Rejection::Old), 5u);
}

TEST(TeamLoopback, RobotsOnOneBroadcastAddress) {
  // Every process on this host hears 127.255.255.255, as every robot hears 192.168.0.255.
  const std::uint16_t port = freeUdpPort();
  const std::string broadcast = "127.255.255.255";
  Section<OwnState> own1("own1"), own3("own3"), ownOther("ownOther");
  Section<teamcomm::TeamData> team1("team1"), team3("team3");
  OwnState a;
  a.pose.x = -1000;
  own1.write(a);
  OwnState b;
  b.pose.x = 2000;
  own3.write(b);

  auto c1 = robot(1, port, broadcast), c3 = robot(3, port, broadcast);
  auto opponent = robot(1, port, broadcast);
  opponent.teamNumber = 7;
  ModuleThread<teamcomm::TeamReceiver> rx1([&] { return std::make_unique<teamcomm::TeamReceiver>(c1, team1); });
  ModuleThread<teamcomm::TeamReceiver> rx3([&] { return std::make_unique<teamcomm::TeamReceiver>(c3, team3); });
  ModuleThread<teamcomm::TeamTransmitter> tx1(
      [&] { return std::make_unique<teamcomm::TeamTransmitter>(c1, own1, nullptr); });
  ModuleThread<teamcomm::TeamTransmitter> tx3(
      [&] { return std::make_unique<teamcomm::TeamTransmitter>(c3, own3, nullptr); });
  ModuleThread<teamcomm::TeamTransmitter> txOther(
      [&] { return std::make_unique<teamcomm::TeamTransmitter>(opponent, ownOther, nullptr); });

  ASSERT_TRUE(waitFor([&] {
    const auto d1 = team1.read(), d3 = team3.read();
    return d1.mates[3].accepted >= 10 && d3.mates[1].accepted >= 10 &&
           d1.droppedCount(Rejection::OwnPacket) >= 10 && d3.droppedCount(Rejection::OwnPacket) >= 10 &&
           d1.droppedCount(Rejection::OtherTeam) >= 10 && d3.droppedCount(Rejection::OtherTeam) >= 10;
  }, 5000));
  const auto d1 = team1.read(), d3 = team3.read();
  EXPECT_TRUE(d1.mates[3].present);
  EXPECT_FLOAT_EQ(d1.mates[3].packet.pose[0], 2000.f);
  EXPECT_TRUE(d3.mates[1].present);
  EXPECT_FLOAT_EQ(d3.mates[1].packet.pose[0], -1000.f);
  EXPECT_EQ(d1.mates[1].accepted, 0u);  // never itself
  EXPECT_EQ(d3.mates[3].accepted, 0u);
  EXPECT_EQ(d1.mates[2].accepted + d3.mates[2].accepted, 0u);
}

}  // namespace
