#include "core/CommandRunner.hpp"

namespace libagent {

std::string_view name(SystemCommand c) {
  switch (c) {
    case SystemCommand::StartRunswift: return "StartRunswift";
    case SystemCommand::StopRunswift: return "StopRunswift";
    case SystemCommand::RestartNaoqi: return "RestartNaoqi";
    case SystemCommand::RestartNetworking: return "RestartNetworking";
    case SystemCommand::FlashChestBoard: return "FlashChestBoard";
    case SystemCommand::Halt: return "Halt";
    case SystemCommand::FlashAll: return "FlashAll";
  }
  return "Unknown";
}

}  // namespace libagent
