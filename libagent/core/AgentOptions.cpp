// Options for libagent (keys agent.*). On a robot the NaoQi glue reads them from a config
// file; the DCM host and the simulator from their command lines.
#include <boost/program_options.hpp>
#include <cmath>
#include <stdexcept>

#include "core/AgentConfig.hpp"
#include "core/SystemCommandRunner.hpp"

namespace po = boost::program_options;

namespace libagent {

void validate(const AgentConfig& c) {
  agentblock::checkNames(c.names);
  auto need = [](bool ok, const char* key, const std::string& why) {
    if (!ok) throw std::invalid_argument(std::string(key) + " " + why);
  };
  need(c.cycleSeconds > 0 && c.cycleSeconds < 1, "agent.cycle_seconds", "must be in (0, 1) s");
  need(c.maxSkips >= 1, "agent.max_skips", "must be at least 1 cycle");
  need(c.sitMinSeconds >= 0, "agent.sit_min_seconds", "must not be negative");
  need(c.sitVelocityFraction > 0 && c.sitVelocityFraction <= 1, "agent.sit_velocity_fraction",
       "must be in (0, 1]");
  need(c.sitStiffness > 0 && c.sitStiffness <= 1, "agent.sit_stiffness", "must be in (0, 1]");
  need(c.relaxSeconds >= 0, "agent.relax_seconds", "must not be negative");
  need(c.sitHoldStiffness >= 0 && c.sitHoldStiffness <= 1, "agent.sit_hold_stiffness", "must be in [0, 1]");
  need(c.clickIntervalCycles >= 1, "agent.click_interval_cycles", "must be at least 1");
  need(c.holdCycles > c.clickIntervalCycles, "agent.hold_cycles",
       "must be longer than agent.click_interval_cycles");
  need(std::isfinite(c.hotJointC), "agent.hot_joint_c", "must be a number");
  need(c.hotHysteresisC >= 0, "agent.hot_hysteresis_c", "must not be negative");
  need(c.lowBattery >= 0 && c.lowBattery <= 1, "agent.low_battery", "must be a charge in [0, 1]");
  need(c.batteryHysteresis >= 0, "agent.battery_hysteresis", "must not be negative");
}

void addAgentOptions(po::options_description& desc) {
  const AgentConfig d;
  desc.add_options()
      ("agent.shm_name", po::value<std::string>()->default_value(d.names.shm),
       "name of libagent's shared-memory block")
      ("agent.sem_name", po::value<std::string>()->default_value(d.names.sem),
       "name of libagent's semaphore")
      ("agent.cycle_seconds", po::value<float>()->default_value(d.cycleSeconds),
       "DCM cycle period (s)")
      ("agent.max_skips", po::value<int>()->default_value(d.maxSkips),
       "cycles without a runswift command before the safety sit (report code: 50)")
      ("agent.sit_min_seconds", po::value<float>()->default_value(d.sitMinSeconds),
       "shortest safety sit (s)")
      ("agent.sit_velocity_fraction", po::value<float>()->default_value(d.sitVelocityFraction),
       "fastest joint speed in the safety sit, as a fraction of the joint's limit")
      ("agent.sit_stiffness", po::value<float>()->default_value(d.sitStiffness),
       "stiffness held during the safety sit")
      ("agent.relax_seconds", po::value<float>()->default_value(d.relaxSeconds),
       "time to ramp stiffness down after the safety sit (s)")
      ("agent.sit_hold_stiffness", po::value<float>()->default_value(d.sitHoldStiffness),
       "stiffness the hips and ankle rolls keep after the safety sit (0: end limp)")
      ("agent.click_interval_cycles", po::value<int>()->default_value(d.clickIntervalCycles),
       "chest-button release that ends a multi-click, in cycles (report: 180 ms)")
      ("agent.hold_cycles", po::value<int>()->default_value(d.holdCycles),
       "chest-button hold that halts the robot, in cycles (report code: 300)")
      ("agent.hot_joint_c", po::value<float>()->default_value(d.hotJointC),
       "joint temperature that is announced (deg C, report: 70)")
      ("agent.hot_hysteresis_c", po::value<float>()->default_value(d.hotHysteresisC),
       "cooling below hot_joint_c - this re-arms the warning (deg C)")
      ("agent.low_battery", po::value<float>()->default_value(d.lowBattery),
       "battery charge (0..1) that is announced")
      ("agent.battery_hysteresis", po::value<float>()->default_value(d.batteryHysteresis),
       "charge above low_battery + this re-arms the warning");
}

AgentConfig agentConfig(const po::variables_map& vm) {
  AgentConfig c;
  auto get = [&](const char* key, auto& field) {
    if (vm.count(key)) field = vm[key].as<std::decay_t<decltype(field)>>();
  };
  get("agent.shm_name", c.names.shm);
  get("agent.sem_name", c.names.sem);
  get("agent.cycle_seconds", c.cycleSeconds);
  get("agent.max_skips", c.maxSkips);
  get("agent.sit_min_seconds", c.sitMinSeconds);
  get("agent.sit_velocity_fraction", c.sitVelocityFraction);
  get("agent.sit_stiffness", c.sitStiffness);
  get("agent.relax_seconds", c.relaxSeconds);
  get("agent.sit_hold_stiffness", c.sitHoldStiffness);
  get("agent.click_interval_cycles", c.clickIntervalCycles);
  get("agent.hold_cycles", c.holdCycles);
  get("agent.hot_joint_c", c.hotJointC);
  get("agent.hot_hysteresis_c", c.hotHysteresisC);
  get("agent.low_battery", c.lowBattery);
  get("agent.battery_hysteresis", c.batteryHysteresis);
  validate(c);
  return c;
}

namespace {
struct CommandKey {
  const char* key;
  std::string SystemCommandConfig::*field;
  const char* help;
};
const CommandKey kCommandKeys[] = {
    {"agent.command.start_runswift", &SystemCommandConfig::startRunswift, "3 clicks, no runswift attached"},
    {"agent.command.stop_runswift", &SystemCommandConfig::stopRunswift, "3 clicks, runswift attached ({pid})"},
    {"agent.command.restart_naoqi", &SystemCommandConfig::restartNaoqi, "3 clicks + foot bumper"},
    {"agent.command.restart_networking", &SystemCommandConfig::restartNetworking, "4 clicks"},
    {"agent.command.flash_chestboard", &SystemCommandConfig::flashChestBoard, "4 clicks + foot bumper"},
    {"agent.command.halt", &SystemCommandConfig::halt, "chest held > 3 s"},
    {"agent.command.flash_all", &SystemCommandConfig::flashAll, "chest held > 3 s + foot bumper"},
};
}  // namespace

void addSystemCommandOptions(po::options_description& desc) {
  const SystemCommandConfig d;
  for (const CommandKey& k : kCommandKeys)
    desc.add_options()(k.key, po::value<std::string>()->default_value(d.*k.field),
                       (std::string("shell command for the gesture: ") + k.help).c_str());
}

SystemCommandConfig systemCommandConfig(const po::variables_map& vm) {
  SystemCommandConfig c;
  for (const CommandKey& k : kCommandKeys)
    if (vm.count(k.key)) c.*k.field = vm[k.key].as<std::string>();
  return c;
}

}  // namespace libagent
