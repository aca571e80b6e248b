#include "perception/behaviour/BehaviourConfig.hpp"

#include <boost/program_options.hpp>
#include <filesystem>
#include <stdexcept>

namespace behaviour {

namespace po = boost::program_options;

namespace {
bool isPythonName(const std::string& s) {
  if (s.empty()) return false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const bool alpha = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    if (!alpha && !(i > 0 && c >= '0' && c <= '9')) return false;
  }
  return true;
}
}  // namespace

void addBehaviourOptions(po::options_description& all) {
  const BehaviourConfig d;
  po::options_description b("Behaviour");
  b.add_options()
      ("behaviour.path", po::value<std::string>()->default_value(d.path),
       "folder of the Python behaviours, reloaded when a .py in it changes (§3.3.1); if the "
       "default is absent the default.* action runs instead")
      ("behaviour.skill", po::value<std::string>()->default_value(d.skill),
       "top-level skill run each Perception cycle (a name the behaviours' registry knows, e.g. "
       "GameController, Striker, Goalie); none: no Python, the default.* action")
      ("behaviour.maxtickms", po::value<double>()->default_value(d.maxTickMs),
       "a Python tick longer than this (ms) is logged as an overrun")
      ("behaviour.trace", po::value<std::string>()->default_value(d.trace),
       "file the top-level skill writes a line per tick to (states, chosen command); empty: off")
      ("behaviour.tracemaxkb", po::value<int>()->default_value(d.traceMaxKb),
       "the trace stops at this size (KiB)");
  all.add(b);
}

void validate(const BehaviourConfig& c) {
  if (c.skill != "none" && !isPythonName(c.skill))
    throw std::invalid_argument("behaviour.skill: '" + c.skill +
                                "' is not a skill name (letters, digits and _, or none)");
  if (!(c.maxTickMs > 0 && c.maxTickMs <= 10'000))
    throw std::invalid_argument("behaviour.maxtickms: must be in (0, 10000] ms");
  if (!(c.traceMaxKb > 0 && c.traceMaxKb <= 1024 * 1024))
    throw std::invalid_argument("behaviour.tracemaxkb: must be in (0, 1048576] KiB");
  if (c.enabled && c.skill != "none") {
    std::error_code ec;
    if (!std::filesystem::is_directory(c.path, ec))
      throw std::invalid_argument("behaviour.path: '" + c.path + "' is not a folder");
  }
}

BehaviourConfig behaviourConfig(const po::variables_map& vm) {
  BehaviourConfig c;
  c.path = vm["behaviour.path"].as<std::string>();
  c.skill = vm["behaviour.skill"].as<std::string>();
  c.maxTickMs = vm["behaviour.maxtickms"].as<double>();
  c.trace = vm["behaviour.trace"].as<std::string>();
  c.traceMaxKb = vm["behaviour.tracemaxkb"].as<int>();
  if (c.skill == "none") {
    c.enabled = false;
    c.note = "behaviour.skill=none: no Python behaviour, Motion runs the default.* action";
  } else if (vm["behaviour.path"].defaulted()) {
    std::error_code ec;
    if (!std::filesystem::is_directory(c.path, ec)) {
      c.enabled = false;
      c.note = "behaviour.path " + c.path +
               " is absent (not a robot?): no Python behaviour, Motion runs the default.* action";
    }
  }
  validate(c);
  return c;
}

}  // namespace behaviour
