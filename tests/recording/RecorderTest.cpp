// The recorder (robot/recording/Recorder.hpp): what Motion and Perception hand it ends up in the
// file in order; the file never grows past record.maxmb and stays readable to its last record.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "recording/Recorder.hpp"
#include "recording/RecordingFile.hpp"

namespace {

using namespace recording;

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("rs-recorder-" + std::to_string(::getpid()) + "-" + name)).string();
}

struct Cycle {
  std::vector<std::uint8_t> pixels = std::vector<std::uint8_t>(320 * 240 * 2, 0x80);
  vision::CameraFrame frame;
  MotionBlackboard motion;
  PerceptionBlackboard perception;
  loc::LocalisationState localisation;
  ActionCommand::All action;
  gc::GameInfo game;
  Cycle() {
    frame.yuyv = pixels.data();
    frame.width = 320;
    frame.height = 240;
  }
  PerceptionTick tick() const { return {frame, true, motion, perception, localisation, action, game}; }
};

TEST(Recorder, RecordsMotionAndPerceptionInOrderAndCountsThem) {
  RecordingConfig c;
  c.path = tempPath("order");
  c.frameEvery = 2;
  Recorder rec(c, "nao1");
  Cycle cy;
  rec.sensors(TouchFrame{});  // not started: nothing
  rec.start();
  EXPECT_TRUE(rec.active());
  for (int i = 0; i < 6; ++i) {
    TouchFrame f;
    f.timestamp = 10'000 * i;
    rec.sensors(f);
    cy.perception.cycles = static_cast<std::uint64_t>(i);
    cy.frame.timestampUs = 10'000 * i;
    rec.perceptionTick(cy.tick());
  }
  rec.stop();
  EXPECT_FALSE(rec.active());
  const RecorderStats s = rec.stats();
  EXPECT_EQ(s.records, 6u + 6u + 3u);  // sensors, perception, every second frame
  EXPECT_EQ(s.frames, 3u);
  EXPECT_EQ(s.dropped, 0u);
  EXPECT_EQ(s.bytes, std::filesystem::file_size(c.path));
  RecordingReader r(c.path);
  std::vector<std::string> types;
  while (auto x = r.next()) types.push_back(x->type);
  ASSERT_EQ(types.size(), 15u);
  EXPECT_EQ(types[0], "sensors");
  EXPECT_EQ(types[1], "camera");  // the frame before the cycle that used it
  EXPECT_EQ(types[2], "perception");
  EXPECT_EQ(types[3], "sensors");
  EXPECT_EQ(types[4], "perception");
  std::filesystem::remove(c.path);
}

TEST(Recorder, NeverGrowsPastItsCapAndEndsOnAWholeRecord) {
  RecordingConfig c;
  c.path = tempPath("cap");
  c.maxMb = 1;
  Recorder rec(c, "nao1");
  Cycle cy;
  rec.start();
  for (int i = 0; i < 20; ++i) rec.perceptionTick(cy.tick());  // 20 x 150 KiB frames: 3 MiB
  rec.stop();
  const RecorderStats s = rec.stats();
  EXPECT_GT(s.capped, 0u);
  EXPECT_LE(std::filesystem::file_size(c.path), 1u << 20);
  RecordingReader r(c.path);
  std::uint64_t n = 0;
  while (r.next()) ++n;
  EXPECT_EQ(n, s.records);
  std::filesystem::remove(c.path);
}

TEST(Recorder, AFileThatCannotBeCreatedIsAnErrorNamingIt) {
  RecordingConfig c;
  c.path = "/nonexistent-dir/x.rsrec";
  Recorder rec(c, "nao1");
  try {
    rec.start();
    FAIL();
  } catch (const RecordingError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.rsrec"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(rec.active());
}

}  // namespace
