// Speech (report §3.2.3): the robot says what is wrong, because nobody may touch a laptop
// during a game. SAY() never blocks its caller and is safe from the real-time Motion thread
// and from DCM callbacks: it only posts the text to a lock-free slot; a low-priority speech
// thread (SCHED_IDLE-like nice level, so it inherits nothing from Motion) runs flite.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace speech {

enum class Output {
  Speaker,  // flite to the sound card (the robot)
  Wav,      // one WAV file per utterance in a directory (a workstation, tests)
  Log,      // only a log line (quiet workstation runs, CI)
  None,
};

struct Config {
  Output output = Output::Log;
  std::string wavDirectory;  // for Output::Wav
};

void configure(const Config& c);
// Waits for queued utterances to finish, then stops the speech thread.
void shutdown();

// Queue an utterance. Never blocks, never allocates on the caller's thread beyond copying
// at most kMaxChars of the text into a fixed slot; if every slot is busy the utterance is
// dropped and counted (speech is advice, not a log).
void say(std::string_view text);
inline constexpr std::size_t kMaxChars = 160;

std::uint64_t spokenCount();   // utterances completed
std::uint64_t droppedCount();  // utterances dropped because all slots were busy

// Blocks until every queued utterance has been synthesised (tests, shutdown).
void waitIdle();

}  // namespace speech

#define SAY(text) ::speech::say(text)
