// The one exported C entry point of libagent.so. Whoever loads the library (the NaoQi glue in
// naoqi/, the DCM test host, the simulator) finds it with dlsym("libagent_entry_points"), checks
// the version and creates Agents through it, so every host exercises the same path NaoQi does.
//
//   auto entry = reinterpret_cast<libagent::EntryPointsFn>(dlsym(h, libagent::kEntrySymbol));
//   const libagent::EntryPoints* ep = entry(libagent::kEntryVersion);   // nullptr: mismatch
//   libagent::AgentApi* a = ep->create(&args);                           // nullptr: see args.error
//   ... a->preCycle(); a->postCycle(); ...
//   ep->destroy(a);
//
// The arguments are C++ objects (the Dcm, the CommandRunner, std::function callbacks, the
// config): host and library are built from the same sources with the same compiler, which the
// version number and the size fields check.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/AgentApi.hpp"
#include "core/AgentConfig.hpp"
#include "core/CommandRunner.hpp"
#include "core/Dcm.hpp"

namespace libagent {

// Bump when anything in this header, AgentApi.hpp, AgentStatus.hpp, Dcm.hpp, CommandRunner.hpp
// or AgentConfig.hpp changes.
inline constexpr std::uint32_t kEntryVersion = 1;
inline constexpr const char* kEntrySymbol = "libagent_entry_points";

struct CreateArgs {
  std::uint32_t argsSize = sizeof(CreateArgs);
  std::uint32_t configSize = sizeof(AgentConfig);
  std::uint32_t statusSize = sizeof(AgentStatus);
  Dcm* dcm = nullptr;
  CommandRunner* runner = nullptr;
  const Speaker* speaker = nullptr;  // may be null: silent
  const Logger* logger = nullptr;    // may be null: stderr
  const AgentConfig* config = nullptr;
  char* error = nullptr;  // on failure, why (NUL-terminated, truncated to errorSize)
  std::size_t errorSize = 0;
};

struct EntryPoints {
  std::uint32_t entryVersion;
  std::uint32_t layoutVersion;  // agentblock::kLayoutVersion of this build
  AgentApi* (*create)(CreateArgs* args) noexcept;
  void (*destroy)(AgentApi* agent) noexcept;
  const char* buildInfo;  // e.g. "libagent 0.1 (core; naoqi glue: not compiled)"
};

using EntryPointsFn = const EntryPoints* (*)(std::uint32_t entryVersion);

}  // namespace libagent

extern "C" {
// nullptr if `entryVersion` is not this library's kEntryVersion.
__attribute__((visibility("default"))) const libagent::EntryPoints* libagent_entry_points(
    std::uint32_t entryVersion);
}
