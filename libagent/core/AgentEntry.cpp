#include "core/AgentEntry.hpp"

#include <cstdio>
#include <exception>

#include "block/AgentBlock.hpp"
#include "core/Agent.hpp"

#include "core/AgentBuildInfo.hpp"  // generated: LIBAGENT_BUILD_INFO

namespace {

void fail(libagent::CreateArgs* a, const char* why) {
  if (a && a->error && a->errorSize > 0) std::snprintf(a->error, a->errorSize, "%s", why);
}

libagent::AgentApi* create(libagent::CreateArgs* a) noexcept {
  using namespace libagent;
  if (!a) return nullptr;
  if (a->argsSize != sizeof(CreateArgs) || a->configSize != sizeof(AgentConfig) ||
      a->statusSize != sizeof(AgentStatus)) {
    fail(a, "libagent: host and library were built from different sources (argument sizes differ)");
    return nullptr;
  }
  if (!a->dcm || !a->runner || !a->config) {
    fail(a, "libagent: create() needs a Dcm, a CommandRunner and a config");
    return nullptr;
  }
  try {
    return new Agent(*a->dcm, *a->runner, a->speaker ? *a->speaker : Speaker{}, *a->config,
                     a->logger ? *a->logger : Logger{});
  } catch (const std::exception& e) {
    fail(a, e.what());
  } catch (...) {
    fail(a, "libagent: unknown error creating the Agent");
  }
  return nullptr;
}

void destroy(libagent::AgentApi* agent) noexcept { delete agent; }

const libagent::EntryPoints kEntryPoints{libagent::kEntryVersion, agentblock::kLayoutVersion, &create,
                                         &destroy, LIBAGENT_BUILD_INFO};

}  // namespace

extern "C" const libagent::EntryPoints* libagent_entry_points(std::uint32_t entryVersion) {
  return entryVersion == libagent::kEntryVersion ? &kEntryPoints : nullptr;
}
