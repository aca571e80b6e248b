// SIGINT and SIGTERM end a GameController tool's loop cleanly (gc_sender, gc_listener): after
// stopOnSignals(), the flag it returns turns true on either signal.
#pragma once

#include <atomic>
#include <csignal>

namespace gcsim {

inline std::atomic<bool>& stopOnSignals() {
  static std::atomic<bool> stop{false};
  const auto onSignal = [](int) { stop.store(true); };
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  return stop;
}

}  // namespace gcsim
