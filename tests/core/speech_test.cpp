// Speech (§3.2.3): SAY() returns at once and flite writes the utterances as WAV files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../support/TextFile.hpp"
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

// Speaks `text` into its own directory and returns the one WAV file's bytes.
static std::string spokenWav(const std::string& text, const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("rs-speech-" + tag + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  speech::configure({speech::Output::Wav, dir.string()});
  SAY(text);
  speech::waitIdle();
  std::string bytes;
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    bytes = testsupport::readText(e.path());
    ++files;
  }
  fs::remove_all(dir);
  EXPECT_EQ(files, 1) << "one utterance, one WAV in " << dir;
  return bytes;
}

TEST(Speech, OverlongTextIsTruncatedToOneSlot) {
  // A slot holds kMaxChars; a longer text is cut there, not copied past the slot's end. flite
  // is deterministic, so the overlong text must sound exactly like its first kMaxChars.
  std::string fits;
  while (fits.size() + 5 <= speech::kMaxChars) fits += "ball ";
  fits.resize(speech::kMaxChars, 'o');
  std::string overlong = fits;
  while (overlong.size() < 10 * speech::kMaxChars) overlong += " goal";
  const std::string a = spokenWav(fits, "fits"), b = spokenWav(overlong, "overlong");
  ASSERT_GT(a.size(), 8000u) << "too short for a spoken sentence";
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << "the overlong text was not cut at kMaxChars";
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
