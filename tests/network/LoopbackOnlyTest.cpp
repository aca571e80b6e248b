// Issue 22: a socket without Options::fieldNetwork never sends beyond 127.0.0.0/8. The refusals
// are checked in a child process moved into a network namespace of its own (only a down
// loopback device, no route anywhere), so that even a broken guard could not put a packet on
// this machine's real network: the kernel would answer "Network is unreachable" instead of the
// guard's "refused", and the test would fail without anything having left.
#include <gtest/gtest.h>
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "transmitter/UdpSocket.hpp"

namespace {

const std::vector<std::uint8_t> kPayload{'R', 'G', 'm', 'e'};

// Runs `check` in a forked child inside a new network namespace; returns the child's exit code,
// or -1 when no namespace can be made here (no CAP_SYS_ADMIN).
template <typename F>
int inOwnNetworkNamespace(F check) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (unshare(CLONE_NEWNET) != 0) _exit(100);
    _exit(check());
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status)) return -2;
  return WEXITSTATUS(status) == 100 ? -1 : WEXITSTATUS(status);
}

TEST(LoopbackOnly, OffHostDestinationsAreRefusedUnlessOnTheField) {
  const int rc = inOwnNetworkNamespace([] {
    net::UdpSocket s(net::UdpSocket::Options{});
    int failures = 0;
    for (const char* to : {"192.168.0.255", "10.0.0.1", "255.255.255.255", "8.8.8.8", "172.16.0.1"}) {
      const bool sent = s.sendTo(kPayload, net::parseIPv4(to, "test"), 13371);
      if (sent || s.error().find("refused: not a loopback address") == std::string::npos) {
        std::fprintf(stderr, "%s: sent=%d error='%s'\n", to, sent, s.error().c_str());
        ++failures;
      }
    }
    // With fieldNetwork the guard lets it through to the kernel, which (in this namespace)
    // has no route: the error is the kernel's, not the guard's.
    net::UdpSocket::Options field;
    field.fieldNetwork = true;
    net::UdpSocket f(field);
    if (f.sendTo(kPayload, net::parseIPv4("192.168.0.255", "test"), 13371) ||
        f.error().find("refused") != std::string::npos) {
      std::fprintf(stderr, "field socket: error='%s'\n", f.error().c_str());
      ++failures;
    }
    return failures;
  });
  if (rc == -1) GTEST_SKIP() << "cannot make a network namespace here";
  EXPECT_EQ(rc, 0);
}

TEST(LoopbackOnly, LoopbackIsSent) {
  net::UdpSocket::Options ro;
  ro.bindAddress = "127.0.0.1";
  net::UdpSocket receiver(ro);
  net::UdpSocket sender(net::UdpSocket::Options{});
  ASSERT_TRUE(sender.sendTo(kPayload, net::parseIPv4("127.0.0.1", "test"), receiver.localPort()))
      << sender.error();
  const auto d = receiver.receive(2'000'000);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->bytes, kPayload);
  EXPECT_TRUE(net::isLoopback(net::parseIPv4("127.255.255.255", "test")));
  EXPECT_FALSE(net::isLoopback(net::parseIPv4("128.0.0.1", "test")));
}

// A zero timeout takes a datagram that has already arrived (the simulator's GameController polls
// its return packets every 10 ms cycle this way) and returns at once when there is none.
TEST(LoopbackOnly, ZeroTimeoutPolls) {
  net::UdpSocket::Options ro;
  ro.bindAddress = "127.0.0.1";
  net::UdpSocket receiver(ro);
  EXPECT_FALSE(receiver.receive(0).has_value());
  net::UdpSocket sender(net::UdpSocket::Options{});
  ASSERT_TRUE(sender.sendTo(kPayload, net::parseIPv4("127.0.0.1", "test"), receiver.localPort()));
  std::optional<net::Datagram> d;
  for (int i = 0; i < 200 && !d; ++i) {  // delivery on loopback is immediate, but be patient
    d = receiver.receive(0);
    if (!d) usleep(1000);
  }
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->bytes, kPayload);
}

}  // namespace
