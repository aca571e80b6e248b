#include "motion/touch/AgentTouch.hpp"

#include <boost/program_options.hpp>
#include <stdexcept>

namespace po = boost::program_options;

AgentTouch::AgentTouch(std::shared_ptr<agentblock::AgentClient> client) : client_(std::move(client)) {
  if (!client_) throw std::invalid_argument("AgentTouch needs a connected AgentClient");
}

TouchFrame AgentTouch::read() {
  const agentblock::SensorFrame& f = client_->waitForFrame();
  TouchFrame out;
  out.sensors = f.sensors;
  out.timestamp = f.timestampUs;
  out.sequence = f.sequence;
  if (first_) {
    // Clicks and standing events from before we attached are not ours.
    lastClicks_ = f.clickSequence;
    lastStanding_ = f.standingSequence;
    first_ = false;
  } else {
    out.missedFrames = f.sequence > lastSequence_ + 1 ? static_cast<std::uint32_t>(f.sequence - lastSequence_ - 1) : 0;
  }
  if (f.clickSequence != lastClicks_) {
    out.buttons.chestClicks = f.lastClicks;  // a burst of several in one skipped gap: the newest
    out.buttons.gestures = static_cast<std::uint32_t>(f.clickSequence - lastClicks_);
    lastClicks_ = f.clickSequence;
  }
  if (f.standingSequence != lastStanding_) {
    out.standing = true;  // §6.3.2: stiffness was just enabled, Motion must do INITIAL
    lastStanding_ = f.standingSequence;
  }
  lastSequence_ = f.sequence;
  totalMissed_ += out.missedFrames;
  return out;
}

void addAgentConnectionOptions(po::options_description& desc) {
  const agentblock::AgentClientConfig d;
  desc.add_options()
      ("agent.shm_name", po::value<std::string>()->default_value(d.names.shm),
       "name of libagent's shared-memory block")
      ("agent.sem_name", po::value<std::string>()->default_value(d.names.sem),
       "name of libagent's semaphore")
      ("agent.timeout_ms", po::value<std::int64_t>()->default_value(d.timeoutMs),
       "no sensor frame from libagent for this long is an error (ms)");
}

agentblock::AgentClientConfig agentConnectionConfig(const po::variables_map& vm) {
  agentblock::AgentClientConfig c;
  if (vm.count("agent.shm_name")) c.names.shm = vm["agent.shm_name"].as<std::string>();
  if (vm.count("agent.sem_name")) c.names.sem = vm["agent.sem_name"].as<std::string>();
  if (vm.count("agent.timeout_ms")) c.timeoutMs = vm["agent.timeout_ms"].as<std::int64_t>();
  agentblock::checkNames(c.names);
  if (c.timeoutMs <= 0)
    throw std::invalid_argument("agent.timeout_ms must be positive, not " + std::to_string(c.timeoutMs));
  return c;
}
