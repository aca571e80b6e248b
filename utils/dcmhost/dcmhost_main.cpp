// dcmhost: run libagent.so under a scripted DCM and record what it commands.
//
//   dcmhost [--agent build/libagent/core/libagent.so] [--clock realtime|lockstep|fast]
//           [--cycles N] [--script sensors.txt] [--record frames.csv] [agent.* options]
//
// Prints a summary (mode, counters, spoken sentences, system commands) when done. With
// --clock realtime a runswift (or tests/libagent/fake_runswift) can attach meanwhile.
#include <boost/program_options.hpp>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "DcmHost.hpp"
#include "SensorScript.hpp"
#include "utils/options.hpp"

namespace po = boost::program_options;

namespace {
volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

void writeCsvHeader(std::ostream& out) {
  out << "cycle,at_us";
  for (auto n : body::Joints::names) out << ",angle." << n;
  for (auto n : body::Joints::names) out << ",stiffness." << n;
  for (std::size_t i = 0; i < body::LEDs::NUM; ++i) out << ",led" << i;
  out << '\n';
}

void writeCsvRow(std::ostream& out, const dcmhost::RecordedFrame& r) {
  out << r.cycle << ',' << r.frame.atUs;
  for (float v : r.frame.angles) out << ',' << v;
  for (float v : r.frame.stiffnesses) out << ',' << v;
  for (float v : r.frame.leds) out << ',' << v;
  out << '\n';
}
}  // namespace

int main(int argc, char** argv) {
  po::options_description desc("dcmhost: run libagent.so under a scripted DCM");
  desc.add_options()
      ("help,h", "this help")
      ("agent", po::value<std::string>()->default_value(DCMHOST_DEFAULT_AGENT), "libagent.so to load")
      ("clock", po::value<std::string>()->default_value("realtime"), "realtime | lockstep | fast")
      ("cycles", po::value<std::uint64_t>()->default_value(0), "cycles to run (0: until the script ends, "
                                                               "or forever without a script; Ctrl-C stops)")
      ("period-us", po::value<std::int64_t>()->default_value(10000), "DCM cycle period (us)")
      ("lockstep-timeout-us", po::value<std::int64_t>()->default_value(20000), "lockstep: longest wait for runswift")
      ("script", po::value<std::string>(), "sensor script (see utils/dcmhost/SensorScript.hpp)")
      ("record", po::value<std::string>(), "write every actuator frame to this CSV file")
      ("verbose,v", "print libagent's log lines");
  libagent::addAgentOptions(desc);
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("dcmhost", argc, argv, desc, vm)) return *exit;
  try {
    dcmhost::DcmHostConfig config;
    config.agentLibrary = vm["agent"].as<std::string>();
    config.agent = libagent::agentConfig(vm);
    const std::string clock = vm["clock"].as<std::string>();
    if (clock == "realtime") config.clock = dcmhost::HostClock::RealTime;
    else if (clock == "lockstep") config.clock = dcmhost::HostClock::Lockstep;
    else if (clock == "fast") config.clock = dcmhost::HostClock::Fast;
    else throw std::invalid_argument("--clock must be realtime, lockstep or fast, not '" + clock + "'");
    config.periodUs = vm["period-us"].as<std::int64_t>();
    config.lockstepTimeoutUs = vm["lockstep-timeout-us"].as<std::int64_t>();
    config.echoLog = vm.count("verbose") > 0;
    config.record = vm.count("record") > 0;

    std::optional<dcmhost::SensorScript> script;
    if (vm.count("script")) script = dcmhost::SensorScript::load(vm["script"].as<std::string>());
    std::uint64_t cycles = vm["cycles"].as<std::uint64_t>();
    if (cycles == 0 && script) cycles = script->lastCycle() + 1;

    dcmhost::DcmHost host(config);
    // Flushed as they happen: a test or a person watching the output file sees each line then.
    std::cout << "dcmhost: loaded " << config.agentLibrary << ": " << host.entry().buildInfo << std::endl;
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    libagent::AgentMode lastMode = host.status().mode;
    for (std::uint64_t i = 0; (cycles == 0 || i < cycles) && !g_stop; ++i) {
      if (script) script->apply(host.cycles(), host.sensors());
      host.cycle();
      const auto s = host.status();
      if (s.mode != lastMode) {
        std::cout << "cycle " << host.cycles() - 1 << ": " << libagent::name(lastMode) << " -> "
                  << libagent::name(s.mode) << std::endl;
        lastMode = s.mode;
      }
    }

    const auto s = host.status();
    const auto& c = s.counters;
    std::cout << "cycles " << c.cycles << ", mode " << libagent::name(s.mode) << (s.headLimp ? " (head limp)" : "")
              << ", runswift pid " << s.runswiftPid << "\n"
              << "commands taken " << c.commandsTaken << ", forwarded " << c.commandsForwarded << ", missed cycles "
              << c.missedCycles << ", grants " << c.grants << ", safety sits " << c.safetySits << "\n"
              << "dropped NaN " << c.nanDropped << ", clamped range " << c.rangeClamped << " velocity "
              << c.velocityClamped << " stiffness " << c.stiffnessClamped << ", refused runswifts "
              << c.refusedClients << ", clicks passed " << c.passedClicks << "\n";
    for (const auto& t : host.spoken()) std::cout << "said: " << t << "\n";
    for (const auto& r : host.commands())
      std::cout << "system command: " << libagent::name(r.command) << " (runswift pid " << r.runswiftPid << ")\n";
    if (vm.count("record")) {
      const std::string path = vm["record"].as<std::string>();
      std::ofstream out(path);
      if (!out) throw std::runtime_error("cannot write '" + path + "'");
      writeCsvHeader(out);
      for (const auto& r : host.recorded()) writeCsvRow(out, r);
      std::cout << "recorded " << host.recorded().size() << " frames to " << path << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "dcmhost: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
