#include "transmitter/OffNaoConfig.hpp"

#include <stdexcept>

#include "transmitter/UdpSocket.hpp"

namespace po = boost::program_options;

namespace offnao {

void addOffNaoOptions(po::options_description& desc) {
  const OffNaoConfig d;
  desc.add_options()
      ("offnao.address", po::value<std::string>()->default_value(d.address),
       "address the Off-Nao transmitter listens on (TCP; loopback unless network.field=true)")
      ("offnao.port", po::value<int>()->default_value(d.port), "Off-Nao TCP port (§3.4.3: 10125)")
      ("offnao.secret", po::value<std::string>()->default_value(d.secret),
       "shared secret Off-Nao commands (recording, remote control) must carry; empty: commands refused")
      ("offnao.allow", po::value<std::string>()->default_value("127.0.0.0/8"),
       "networks a client may connect from, comma-separated (a.b.c.d/n)")
      ("offnao.maxclients", po::value<int>()->default_value(d.maxClients),
       "Off-Nao clients at once; more connections are closed and counted")
      ("offnao.queuekb", po::value<int>()->default_value(d.queueKb),
       "KiB of stream a slow client may have waiting before messages to it are dropped");
}

std::vector<Network> parseNetworks(const std::string& text, const std::string& what) {
  std::vector<Network> out;
  std::size_t at = 0;
  while (at <= text.size()) {
    std::size_t end = text.find(',', at);
    if (end == std::string::npos) end = text.size();
    std::string item = text.substr(at, end - at);
    const auto first = item.find_first_not_of(" \t");
    const auto last = item.find_last_not_of(" \t");
    item = first == std::string::npos ? "" : item.substr(first, last - first + 1);
    at = end + 1;
    if (item.empty()) continue;
    int bits = 32;
    std::string addr = item;
    if (const auto slash = item.find('/'); slash != std::string::npos) {
      addr = item.substr(0, slash);
      const std::string b = item.substr(slash + 1);
      if (b.empty() || b.size() > 2 || b.find_first_not_of("0123456789") != std::string::npos || std::stoi(b) > 32)
        throw std::invalid_argument(what + ": '" + item + "' has a bad prefix length (0..32)");
      bits = std::stoi(b);
    }
    Network n;
    n.address = net::parseIPv4(addr, what);
    n.mask = bits == 0 ? 0 : ~std::uint32_t{0} << (32 - bits);
    out.push_back(n);
  }
  return out;
}

OffNaoConfig offNaoConfig(const po::variables_map& vm) {
  OffNaoConfig c;
  c.address = options::valueOr(vm, "offnao.address", c.address);
  c.port = static_cast<std::uint16_t>(options::inRange(options::valueOr(vm, "offnao.port", int{c.port}), 0, 65535, "offnao.port"));
  c.secret = options::valueOr(vm, "offnao.secret", c.secret);
  c.allow = parseNetworks(options::valueOr(vm, "offnao.allow", std::string("127.0.0.0/8")), "offnao.allow");
  c.maxClients = static_cast<int>(options::inRange(options::valueOr(vm, "offnao.maxclients", c.maxClients), 1, 64, "offnao.maxclients"));
  c.queueKb = static_cast<int>(options::inRange(options::valueOr(vm, "offnao.queuekb", c.queueKb), 64, 65536, "offnao.queuekb"));
  c.fieldNetwork = options::valueOr(vm, "network.field", c.fieldNetwork);
  const std::uint32_t a = net::parseIPv4(c.address, "offnao.address");
  if (!c.fieldNetwork && !net::isLoopback(a))
    throw std::invalid_argument("offnao.address: " + c.address +
                                " is not a loopback address (127.x.x.x); listening beyond this machine needs "
                                "network.field=true, which the robot's field.cfg sets");
  return c;
}

}  // namespace offnao
