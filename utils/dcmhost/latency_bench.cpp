// libagent_latency_bench: the two hand-over latencies of the shared block (libagent issue),
// measured with the real pieces: libagent.so loaded by the DCM host at 100 Hz real time, and a
// second process using runswift's AgentTouch and AgentEffector.
//
//   touch:    libagent's post-cycle publishes a frame (publishedNs) -> AgentTouch::read() returns
//   effector: AgentEffector::actuate() publishes a command (writtenNs) -> libagent's next
//             pre-cycle reads it. runswift writes right after it wakes and the DCM's pre-cycle
//             comes at the next 10 ms tick, so this is dominated by the wait for that tick
//             (about one period minus runswift's own cycle); the figure shows that nothing adds
//             to it.
//
//   With --clock lockstep (the simulator's clock) the host instead waits for each command, so
//   the effector figure is the pure hand-over: write -> futex wake of the host -> pre-cycle.
//
//   libagent_latency_bench [--clock realtime|lockstep] [--cycles 10000] [--warmup 200]
//                          [--period-us 10000] [--rt]
// Prints median, p99 and max of each. Not a test: no thresholds.
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "DcmHost.hpp"
#include "block/AgentClient.hpp"
#include "motion/effector/AgentEffector.hpp"
#include "motion/touch/AgentTouch.hpp"
#include "utils/options.hpp"
#include "utils/time.hpp"

namespace po = boost::program_options;

namespace {

std::string stats(std::vector<std::uint64_t> v) {
  if (v.empty()) return "no samples";
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  const std::size_t p99 = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(n))) - 1;
  char buf[160];
  std::snprintf(buf, sizeof buf, "median %8.1f us   p99 %8.1f us   max %8.1f us   (n = %zu)", v[n / 2] / 1e3,
                v[p99] / 1e3, v.back() / 1e3, n);
  return buf;
}

bool tryRealtime(int priority) {
  sched_param p{};
  p.sched_priority = priority;
  return sched_setscheduler(0, SCHED_FIFO, &p) == 0;
}

// The runswift side, in a child process.
int runswiftSide(const agentblock::AgentClientConfig& cc, std::uint64_t frames, std::uint64_t warmup, bool rt,
                 int out) {
  const bool gotRt = rt && tryRealtime(50);
  std::shared_ptr<agentblock::AgentClient> client;
  for (int tries = 0; !client; ++tries) {
    try {
      client = std::make_shared<agentblock::AgentClient>(cc);
    } catch (const agentblock::AgentRefused& e) {
      if (tries > 5000) {
        dprintf(out, "runswift side could not attach: %s\n", e.what());
        return 1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  AgentTouch touch(client);
  AgentEffector effector(client);
  std::vector<std::uint64_t> wake;
  wake.reserve(frames);
  std::uint64_t missed = 0;
  JointValues joints;
  ActionCommand::LED leds;
  for (std::uint64_t i = 0; i < warmup + frames; ++i) {
    const TouchFrame f = touch.read();
    const std::uint64_t lat = rstime::nowNs() - client->lastFrame().publishedNs;
    if (i >= warmup) {
      wake.push_back(lat);
      missed += f.missedFrames;
    }
    joints.angles = f.sensors.jointAngles;  // hold still: the figure is about the hand-over
    joints.stiffnesses.fill(0.0f);
    effector.actuate(joints, leds);
  }
  dprintf(out, "post-cycle -> AgentTouch::read() returns:    %s, %llu frames missed%s\n", stats(wake).c_str(),
          static_cast<unsigned long long>(missed), rt ? (gotRt ? ", SCHED_FIFO" : ", SCHED_FIFO refused") : "");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description desc("libagent_latency_bench");
  desc.add_options()("help,h", "this help")
      ("agent", po::value<std::string>()->default_value(DCMHOST_DEFAULT_AGENT), "libagent.so")
      ("cycles", po::value<std::uint64_t>()->default_value(10000), "measured cycles")
      ("warmup", po::value<std::uint64_t>()->default_value(200), "cycles before measuring")
      ("period-us", po::value<std::int64_t>()->default_value(10000), "DCM period (us)")
      ("clock", po::value<std::string>()->default_value("realtime"), "realtime | lockstep")
      ("rt", "ask for SCHED_FIFO in both processes (reported if refused)");
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("libagent_latency_bench", argc, argv, desc, vm)) return *exit;
  const std::uint64_t cycles = vm["cycles"].as<std::uint64_t>(), warmup = vm["warmup"].as<std::uint64_t>();
  const bool rt = vm.count("rt") > 0;

  agentblock::AgentClientConfig cc;
  const std::string suffix = std::to_string(::getpid());
  cc.names.shm = "/libagent-bench-memory-" + suffix;
  cc.names.sem = "/libagent-bench-semaphore-" + suffix;
  cc.timeoutMs = 5000;

  int fds[2];
  if (::pipe(fds) != 0) {
    std::perror("pipe");
    return 1;
  }
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(fds[0]);
    ::_exit(runswiftSide(cc, cycles, warmup, rt, fds[1]));
  }
  ::close(fds[1]);

  std::vector<std::uint64_t> read;
  std::string hostInfo;
  bool gotRt = false;
  try {
    gotRt = rt && tryRealtime(60);
    dcmhost::DcmHostConfig config;
    config.agentLibrary = vm["agent"].as<std::string>();
    config.agent.names = cc.names;
    const std::string clock = vm["clock"].as<std::string>();
    if (clock == "realtime") config.clock = dcmhost::HostClock::RealTime;
    else if (clock == "lockstep") config.clock = dcmhost::HostClock::Lockstep;
    else throw std::invalid_argument("--clock must be realtime or lockstep, not '" + clock + "'");
    config.lockstepTimeoutUs = 100'000;
    config.periodUs = vm["period-us"].as<std::int64_t>();
    config.record = false;
    dcmhost::DcmHost host(config);
    hostInfo = host.entry().buildInfo;
    read.reserve(cycles);
    std::uint64_t taken = 0;
    // Until the runswift side is attached and done warming up, then the measured cycles.
    for (std::uint64_t i = 0; i < 100000 && read.size() < cycles; ++i) {
      host.cycle();
      const auto s = host.status();
      if (s.counters.commandsTaken != taken) {
        taken = s.counters.commandsTaken;
        if (taken > warmup) read.push_back(s.lastCommandLatencyNs);
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "libagent_latency_bench: " << e.what() << "\n";
    ::kill(child, SIGKILL);
  }
  std::string childOut;
  char buf[512];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) childOut.append(buf, static_cast<std::size_t>(n));
  int status = 0;
  ::waitpid(child, &status, 0);

  std::string load;
  std::ifstream("/proc/loadavg") >> load;
  std::cout << hostInfo << "; " << std::thread::hardware_concurrency() << " CPUs, load average " << load
            << ", clock " << vm["clock"].as<std::string>() << ", period " << vm["period-us"].as<std::int64_t>()
            << " us\n"
            << childOut
            << "AgentEffector::actuate() -> next pre-cycle:  " << stats(read)
            << (rt ? (gotRt ? ", SCHED_FIFO" : ", SCHED_FIFO refused") : "") << "\n";
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 && !read.empty() ? 0 : 1;
}
