// The Off-Nao transmitter's options (offnao.*; issue 18, report §3.4.3).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "utils/options.hpp"

namespace offnao {

struct Network {
  std::uint32_t address = 0, mask = 0;  // host order
  bool contains(std::uint32_t a) const { return (a & mask) == (address & mask); }
};

struct OffNaoConfig {
  std::string address = "127.0.0.1";  // offnao.address: where to listen (loopback unless network.field)
  std::uint16_t port = 10125;         // offnao.port (0: any free port, tests)
  std::string secret;                 // offnao.secret: commands need it; empty: no commands at all
  std::vector<Network> allow{{0x7F000000u, 0xFF000000u}};  // offnao.allow: 127.0.0.0/8
  int maxClients = 4;                 // offnao.maxclients
  int queueKb = 4096;                 // offnao.queuekb: per client, then messages are dropped
  bool fieldNetwork = false;          // network.field
};

void addOffNaoOptions(options::po::options_description& desc);
// std::invalid_argument naming the key on a bad value.
OffNaoConfig offNaoConfig(const options::po::variables_map& vm);
// "127.0.0.0/8, 192.168.1.0/24" (a bare address is /32); std::invalid_argument naming `what`.
std::vector<Network> parseNetworks(const std::string& text, const std::string& what);

}  // namespace offnao
