#include "block/LayoutCheck.hpp"

#include "block/AgentBlock.hpp"

namespace agentblock {

LayoutId thisLayout() { return {kMagic, kLayoutVersion, static_cast<std::uint32_t>(sizeof(Block))}; }

std::optional<std::string> layoutMismatch(const LayoutId& theirs, const char* theirRole,
                                          const char* ourRole) {
  const LayoutId ours = thisLayout();
  if (theirs.magic != ours.magic)
    return std::string(theirRole) + "'s block has the wrong magic number (not a libagent block)";
  if (theirs.version == ours.version && theirs.size == ours.size) return std::nullopt;
  std::string why = std::string(theirRole) + " uses shared-block layout v" +
                    std::to_string(theirs.version) + " (" + std::to_string(theirs.size) +
                    " bytes), this " + ourRole + " uses v" + std::to_string(ours.version) + " (" +
                    std::to_string(ours.size) + " bytes)";
  if (theirs.version == ours.version)
    why += "; same version but different sizes: someone changed the layout without bumping "
           "agentblock::kLayoutVersion";
  why += "; rebuild and upload both libagent and runswift (nao_sync -ar)";
  return why;
}

}  // namespace agentblock
