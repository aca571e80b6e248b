// Whether two builds agree on the block's layout (§3.1: libagent and runswift are separate
// binaries, uploaded separately by nao_sync -a / -r, so they can be out of step). Both sides use
// this one function, so they refuse each other for the same reason and say it the same way.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace agentblock {

struct LayoutId {
  std::uint64_t magic;
  std::uint32_t version;
  std::uint32_t size;  // bytes
};

// This build's layout.
LayoutId thisLayout();

// nullopt when `theirs` matches this build; otherwise the reason, naming both layouts, e.g.
// "libagent uses shared-block layout v2 (2560 bytes), this runswift uses v1 (2496 bytes);
// rebuild and upload both libagent and runswift (nao_sync -ar)".
// `theirRole` and `ourRole` are "libagent" or "runswift".
std::optional<std::string> layoutMismatch(const LayoutId& theirs, const char* theirRole,
                                          const char* ourRole);

}  // namespace agentblock
