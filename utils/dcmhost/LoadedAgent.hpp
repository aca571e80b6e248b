// libagent.so loaded the way NaoQi loads it: dlopen(), then the one C entry point
// (core/AgentEntry.hpp). The library stays loaded while any Agent made from it lives.
#pragma once

#include <memory>
#include <string>

#include "core/AgentEntry.hpp"

namespace dcmhost {

class AgentLibrary {
 public:
  // Throws std::runtime_error naming the path and dlerror() or the version mismatch.
  explicit AgentLibrary(const std::string& path);
  ~AgentLibrary();
  AgentLibrary(const AgentLibrary&) = delete;
  AgentLibrary& operator=(const AgentLibrary&) = delete;

  const libagent::EntryPoints& entry() const { return *entry_; }
  const std::string& path() const { return path_; }

  struct Deleter {
    const libagent::EntryPoints* entry;
    void operator()(libagent::AgentApi* a) const { entry->destroy(a); }
  };
  using AgentPtr = std::unique_ptr<libagent::AgentApi, Deleter>;
  // Throws std::runtime_error with the library's reason.
  AgentPtr create(libagent::Dcm& dcm, libagent::CommandRunner& runner, const libagent::Speaker& speaker,
                  const libagent::Logger& logger, const libagent::AgentConfig& config) const;

 private:
  std::string path_;
  void* handle_ = nullptr;
  const libagent::EntryPoints* entry_ = nullptr;
};

}  // namespace dcmhost
