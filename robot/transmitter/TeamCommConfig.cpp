#include "transmitter/TeamCommConfig.hpp"

#include <stdexcept>

#include "transmitter/TeamPacket.hpp"
#include "transmitter/UdpSocket.hpp"
#include "utils/options.hpp"

namespace po = boost::program_options;

namespace teamcomm {
namespace {
const TeamCommConfig kDefaults{};
}  // namespace

void addTeamCommOptions(po::options_description& options) {
  const TeamCommConfig& d = kDefaults;
  options.add_options()
      ("transmitter.address", po::value<std::string>()->default_value(d.address),
       "team broadcast address")
      ("transmitter.port", po::value<int>()->default_value(d.port),
       "team communication UDP port (sending and receiving)")
      ("transmitter.rate", po::value<double>()->default_value(d.rateHz),
       "team packets per second")
      ("receiver.address", po::value<std::string>()->default_value(d.bindAddress),
       "local address to receive team packets on")
      ("receiver.players", po::value<int>()->default_value(d.players),
       "player numbers of our team are 1..this; packets from others are dropped")
      ("receiver.timeout", po::value<int>()->default_value(static_cast<int>(d.timeoutUs / 1000)),
       "ms after which a team-mate's data ages out");
}

TeamCommConfig teamCommConfig(const po::variables_map& vm) {
  TeamCommConfig c;
  c.address = options::valueOr(vm, "transmitter.address", c.address);
  c.port = static_cast<std::uint16_t>(
      options::inRange(options::valueOr(vm, "transmitter.port", int{c.port}), 1, 65535, "transmitter.port"));
  c.rateHz = options::valueOr(vm, "transmitter.rate", c.rateHz);
  c.bindAddress = options::valueOr(vm, "receiver.address", c.bindAddress);
  c.fieldNetwork = options::valueOr(vm, "network.field", c.fieldNetwork);
  c.players = static_cast<std::uint8_t>(
      options::inRange(options::valueOr(vm, "receiver.players", int{c.players}), 1, kMaxPlayer, "receiver.players"));
  c.timeoutUs = 1000 * options::inRange(options::valueOr(vm, "receiver.timeout", 2000), 100, 600000, "receiver.timeout");
  c.teamNumber = static_cast<std::uint8_t>(
      options::inRange(options::integerOr(vm, "player.team", c.teamNumber), 0, 255, "player.team"));
  c.playerNumber = static_cast<std::uint8_t>(
      options::inRange(options::integerOr(vm, "player.number", c.playerNumber), 1, kMaxPlayer, "player.number"));
  validate(c);
  return c;
}

void validate(const TeamCommConfig& c) {
  const std::uint32_t to = net::parseIPv4(c.address, "transmitter.address");
  if (!c.fieldNetwork && !net::isLoopback(to))
    throw std::invalid_argument("transmitter.address: " + c.address +
                                " is not a loopback address (127.x.x.x); sending beyond this "
                                "machine needs network.field=true, which the robot's field.cfg sets");
  net::parseIPv4(c.bindAddress, "receiver.address");
  // port 0 (any free port) is allowed here for tests; the option itself must be 1..65535.
  if (!(c.rateHz > 0 && c.rateHz <= 50))
    throw std::invalid_argument("transmitter.rate: " + std::to_string(c.rateHz) +
                                " is outside (0, 50] Hz");
  if (c.players < 1 || c.players > kMaxPlayer)
    throw std::invalid_argument("receiver.players: " + std::to_string(c.players) +
                                " is outside 1.." + std::to_string(kMaxPlayer));
  if (c.playerNumber < 1 || c.playerNumber > c.players)
    throw std::invalid_argument("player.number: " + std::to_string(c.playerNumber) +
                                " is outside 1..receiver.players (" + std::to_string(c.players) +
                                ")");
  if (c.timeoutUs <= 0) throw std::invalid_argument("receiver.timeout: must be positive");
}

}  // namespace teamcomm
