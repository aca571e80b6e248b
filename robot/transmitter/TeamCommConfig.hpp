// Configuration of team communication (§3.4.2): transmitter.* (the 2010 keys, digest §3.3,
// with the 2010 defaults 192.168.0.255:13371) and receiver.*.
#pragma once

#include <boost/program_options.hpp>
#include <cstdint>
#include <string>

#include "utils/time.hpp"

namespace teamcomm {

struct TeamCommConfig {
  std::string address = "127.255.255.255";  // transmitter.address: the team's broadcast address
                                            // (the robot's field.cfg: 192.168.0.255)
  std::uint16_t port = 13371;             // transmitter.port: sending and receiving
  double rateHz = 5.0;                    // transmitter.rate (§3.4.2: 5 Hz)
  std::string bindAddress = "0.0.0.0";    // receiver.address
  // network.field: may send beyond loopback (only the robot's field.cfg sets it). Off, a
  // transmitter.address outside 127.0.0.0/8 is a configuration error.
  bool fieldNetwork = false;
  std::uint8_t players = 3;               // receiver.players: our team's player numbers 1..n
                                          // (SPL 2010 fielded three robots a team)
  rstime::Microseconds timeoutUs = 2'000'000;  // receiver.timeout: a team-mate's data ages out
  std::uint8_t teamNumber = 19;           // player.team
  std::uint8_t playerNumber = 2;          // player.number
};

void addTeamCommOptions(boost::program_options::options_description& options);
// Throws std::invalid_argument naming the key for a bad value.
TeamCommConfig teamCommConfig(const boost::program_options::variables_map& vm);
void validate(const TeamCommConfig& c);

}  // namespace teamcomm
