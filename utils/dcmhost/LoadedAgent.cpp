#include "LoadedAgent.hpp"

#include <dlfcn.h>

#include <stdexcept>

namespace dcmhost {

AgentLibrary::AgentLibrary(const std::string& path) : path_(path) {
  // RTLD_LOCAL: like NaoQi, keep the module's symbols to itself.
  handle_ = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle_) throw std::runtime_error("cannot load libagent '" + path + "': " + ::dlerror());
  void* sym = ::dlsym(handle_, libagent::kEntrySymbol);
  if (!sym) {
    const std::string why = ::dlerror();
    ::dlclose(handle_);
    throw std::runtime_error("'" + path + "' has no " + libagent::kEntrySymbol + ": " + why +
                             " (not a libagent.so?)");
  }
  entry_ = reinterpret_cast<libagent::EntryPointsFn>(sym)(libagent::kEntryVersion);
  if (!entry_) {
    ::dlclose(handle_);
    throw std::runtime_error("'" + path + "' does not speak entry version " +
                             std::to_string(libagent::kEntryVersion) + ": host and libagent are from different builds");
  }
}

AgentLibrary::~AgentLibrary() {
  if (handle_) ::dlclose(handle_);
}

AgentLibrary::AgentPtr AgentLibrary::create(libagent::Dcm& dcm, libagent::CommandRunner& runner,
                                            const libagent::Speaker& speaker, const libagent::Logger& logger,
                                            const libagent::AgentConfig& config) const {
  char error[512] = {};
  libagent::CreateArgs args;
  args.dcm = &dcm;
  args.runner = &runner;
  args.speaker = &speaker;
  args.logger = &logger;
  args.config = &config;
  args.error = error;
  args.errorSize = sizeof error;
  libagent::AgentApi* a = entry_->create(&args);
  if (!a) throw std::runtime_error(std::string("libagent refused to start: ") + error);
  return AgentPtr(a, Deleter{entry_});
}

}  // namespace dcmhost
