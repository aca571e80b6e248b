// gc_listener: a command-line GameControllerTester. Listens on the GameController port (or reads
// a pcap capture) and prints each packet as one JSON line: every field decoded, or the reason
// the robot's receiver would reject it.
//
//   gc_listener                                  # live, port 3838, any version
//   gc_listener --team 19 --player 2             # also our team's view (or not_our_team)
//   gc_listener --pcap game.pcap --port 3838     # datagrams to that port in a capture
#include <atomic>
#include <boost/program_options.hpp>
#include <csignal>
#include <fstream>
#include <iostream>
#include <iterator>

#include "GcJson.hpp"
#include "Pcap.hpp"
#include "StopSignal.hpp"
#include "transmitter/UdpSocket.hpp"
#include "utils/options.hpp"
#include "utils/ReadFile.hpp"

namespace po = boost::program_options;

int main(int argc, char** argv) {
  po::options_description desc("gc_listener: print GameController packets as JSON lines");
  std::string version = "auto", pcapPath, bind = "0.0.0.0";
  int port = 3838, team = -1, player = 1;
  long count = 0;
  double timeoutS = 0;
  desc.add_options()
      ("help,h", "this help")
      ("version,v", po::value<std::string>(&version)->default_value(version),
       "protocol version: 7, 18 or auto (whatever each packet claims)")
      ("port,p", po::value<int>(&port)->default_value(port), "UDP port to listen on / filter a capture by")
      ("bind,b", po::value<std::string>(&bind)->default_value(bind), "local address to listen on")
      ("team,t", po::value<int>(&team), "our team number: also print our team's view")
      ("player", po::value<int>(&player)->default_value(player), "our player number (with --team)")
      ("pcap", po::value<std::string>(&pcapPath), "read datagrams from this pcap file instead")
      ("count,n", po::value<long>(&count)->default_value(0), "stop after this many packets (0: never)")
      ("timeout", po::value<double>(&timeoutS)->default_value(0),
       "stop after this many seconds without a packet (0: never)");
  try {
    po::variables_map vm;
    if (const auto exit = options::parseToolCommandLine("gc_listener", argc, argv, desc, vm)) return *exit;
    gcjson::DecodeOptions o;
    if (version == "7") o.version = 7;
    else if (version == "18") o.version = 18;
    else if (version != "auto") throw std::invalid_argument("--version must be 7, 18 or auto, not '" + version + "'");
    if (port < 1 || port > 65535) throw std::invalid_argument("--port must be 1..65535");
    if (vm.count("team")) {
      if (team < 0 || team > 255) throw std::invalid_argument("--team must be 0..255");
      o.team = static_cast<std::uint8_t>(team);
    }
    if (player < 1 || player > 20) throw std::invalid_argument("--player must be 1..20");
    o.player = static_cast<std::uint8_t>(player);

    long printed = 0;
    auto print = [&](std::int64_t t, std::uint32_t from, std::uint16_t fromPort,
                     const std::vector<std::uint8_t>& bytes) {
      gcjson::Json line = {{"time_us", t},
                           {"from", net::formatIPv4(from) + ":" + std::to_string(fromPort)},
                           {"length", bytes.size()}};
      line.update(gcjson::describeDatagram(bytes, o));  // the packet's fields after ours, in order
      std::cout << gcjson::dump(line) << std::endl;
      ++printed;
    };

    if (!pcapPath.empty()) {
      const std::string bytes = rsfile::readFile(pcapPath, rsfile::kBinaryDataMaxBytes, "capture");
      const std::vector<std::uint8_t> file(bytes.begin(), bytes.end());
      auto capture = pcap::parse(file);
      if (!capture) throw std::runtime_error(pcapPath + ": " + capture.rejection());
      for (const auto& d : capture->datagrams) {
        if (d.dstPort != port) continue;
        print(d.timestampUs, d.srcAddress, d.srcPort, d.payload);
        if (count > 0 && printed >= count) break;
      }
      std::cerr << "gc_listener: " << printed << " datagrams to port " << port << " of "
                << capture->frames << " frames (" << capture->skipped << " not IPv4/UDP)\n";
      return 0;
    }

    net::UdpSocket::Options so;
    so.bindAddress = bind;
    so.port = static_cast<std::uint16_t>(port);
    net::UdpSocket socket(so);
    const std::atomic<bool>& stop = gcsim::stopOnSignals();
    rstime::Microseconds lastUs = rstime::nowUs();
    while (!stop.load()) {
      if (auto d = socket.receive(100'000)) {
        lastUs = d->receivedUs;
        print(d->receivedUs, d->fromAddress, d->fromPort, d->bytes);
        if (count > 0 && printed >= count) break;
      } else if (timeoutS > 0 && rstime::nowUs() - lastUs > static_cast<rstime::Microseconds>(timeoutS * 1e6)) {
        break;
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "gc_listener: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
