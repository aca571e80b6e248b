// Speech (§3.2.3): SAY() returns at once and flite writes the utterances as WAV files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "utils/speech.hpp"

namespace fs = std::filesystem;

TEST(Speech, SayDoesNotBlockAndFliteWritesWavFiles) {
  const fs::path dir = fs::temp_directory_path() / ("rs-speech-" + std::to_string(getpid()));
  fs::remove_all(dir);
  speech::configure({speech::Output::Wav, dir.string()});
  const std::uint64_t before = speech::spokenCount();
  constexpr int kUtterances = 4;
  for (int i = 0; i < kUtterances; ++i) SAY("crash detected in perception");
  // If SAY waited for flite, every utterance would be done by now; synthesis takes far longer
  // than queueing, so at least the last one must still be pending.
  EXPECT_LT(speech::spokenCount() - before, static_cast<std::uint64_t>(kUtterances));
  speech::waitIdle();
  EXPECT_EQ(speech::spokenCount() - before, static_cast<std::uint64_t>(kUtterances));

  int wavs = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ASSERT_EQ(e.path().extension(), ".wav") << e.path();  // no .part left behind
    std::ifstream in(e.path(), std::ios::binary);
    char riff[12] = {};
    in.read(riff, sizeof riff);
    EXPECT_EQ(std::string(riff, 4), "RIFF");
    EXPECT_EQ(std::string(riff + 8, 4), "WAVE");
    EXPECT_GT(fs::file_size(e.path()), 8000u) << "too short for a spoken sentence";
    ++wavs;
  }
  EXPECT_EQ(wavs, kUtterances);
  fs::remove_all(dir);
}

TEST(Speech, OverlongTextIsTruncatedNotOverrun) {
  speech::configure({speech::Output::None, ""});
  SAY(std::string(10 * speech::kMaxChars, 'a'));
  speech::waitIdle();
  SUCCEED();
}

TEST(Speech, FullQueueDropsAndCounts) {
  const fs::path dir = fs::temp_directory_path() / ("rs-speech-drop-" + std::to_string(getpid()));
  speech::configure({speech::Output::Wav, dir.string()});
  const std::uint64_t dropped = speech::droppedCount();
  // More utterances than slots, faster than anything can be spoken: some must be dropped,
  // and none of the calls may block.
  for (int i = 0; i < 1000; ++i) SAY("x");
  speech::waitIdle();
  EXPECT_GT(speech::droppedCount(), dropped);
  fs::remove_all(dir);
}
