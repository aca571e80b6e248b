// gc_sender: the project's GameController for simulated matches and tests. Plays a game script
// (see GameScript.hpp, examples in config/gamecontroller/) and prints one JSON line per command
// applied and per return packet received.
//
//   gc_sender --script config/gamecontroller/match-v7.gcs --address 127.255.255.255
#include <boost/program_options.hpp>
#include <csignal>
#include <iostream>

#include "GameControllerSender.hpp"
#include "StopSignal.hpp"
#include "utils/options.hpp"

namespace po = boost::program_options;

int main(int argc, char** argv) {
  po::options_description desc("gc_sender: play a game script as a GameController");
  gcsim::SenderOptions o;
  std::string script;
  int port = o.port, returnPort = o.returnPort;
  desc.add_options()
      ("help,h", "this help")
      ("script,s", po::value<std::string>(&script)->required(), "the game script to play")
      ("version,v", po::value<int>(&o.version)->default_value(o.version), "protocol version: 7 or 18")
      ("address,a", po::value<std::string>(&o.address)->default_value(o.address),
       "destination (broadcast) address; 127.255.255.255 reaches every process on this host")
      ("port,p", po::value<int>(&port)->default_value(port), "destination UDP port")
      ("return-port,r", po::value<int>(&returnPort)->default_value(returnPort),
       "UDP port for return packets (0: 3838 for v7, 3939 for v18)")
      ("bind,b", po::value<std::string>(&o.bindAddress)->default_value(o.bindAddress),
       "local address to send from and receive return packets on")
      ("rate", po::value<double>(&o.rateHz)->default_value(o.rateHz), "packets per second")
      ("forever", "keep broadcasting the last state after the script's 'end'")
      ("field-network", "allow an --address outside 127.0.0.0/8 (a real field's network)")
      ("goals-yellow", "v7: send YELLOW as both teams' goal colour, as the 2013 GameController's defaults do");
  po::variables_map vm;
  try {
    if (const auto exit = options::parseToolCommandLine("gc_sender", argc, argv, desc, vm)) return *exit;
    if (port < 1 || port > 65535) throw std::invalid_argument("--port must be 1..65535");
    if (returnPort < 0 || returnPort > 65535) throw std::invalid_argument("--return-port must be 0..65535");
    o.port = static_cast<std::uint16_t>(port);
    o.returnPort = static_cast<std::uint16_t>(returnPort);
    o.stopAtEnd = !vm.count("forever");
    o.fieldNetwork = vm.count("field-network") > 0;
    o.bothGoalsYellow = vm.count("goals-yellow") > 0;
    gcsim::GameControllerSender sender(o, gcsim::loadGameScript(script), [](const std::string& line) {
      std::cout << line << std::endl;
    });
    sender.run(gcsim::stopOnSignals());
    std::cerr << "gc_sender: " << sender.packetsSent() << " packets sent, "
              << sender.returnsReceived() << " return packets\n";
  } catch (const std::exception& e) {
    std::cerr << "gc_sender: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
