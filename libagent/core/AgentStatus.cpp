#include "core/AgentStatus.hpp"

namespace libagent {

std::string_view name(AgentMode m) {
  switch (m) {
    case AgentMode::NoContact: return "NoContact";
    case AgentMode::Runswift: return "Runswift";
    case AgentMode::Limp: return "Limp";
    case AgentMode::SafetySit: return "SafetySit";
  }
  return "Unknown";
}

}  // namespace libagent
