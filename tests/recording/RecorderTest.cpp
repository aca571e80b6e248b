// The recorder (robot/recording/Recorder.hpp): what Motion and Perception hand it ends up in the
// file in order; the file never grows past record.maxmb and stays readable to its last record.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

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
  teamcomm::TeamData team;
  Cycle() {
    frame.yuyv = pixels.data();
    frame.width = 320;
    frame.height = 240;
  }
  PerceptionTick tick() const { return {frame, true, motion, perception, localisation, action, game, team, 0}; }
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

// record.files=N: a ring of files of record.maxmb each; the oldest go, the newest N stay, and
// each is a recording on its own (what the replay and recording_dump read).
namespace {
std::vector<std::filesystem::path> filesStartingWith(const std::string& prefix) {
  std::vector<std::filesystem::path> out;
  const std::filesystem::path p(prefix);
  for (const auto& e : std::filesystem::directory_iterator(p.parent_path()))
    if (e.path().filename().string().rfind(p.filename().string(), 0) == 0) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}
// A ring of `files` 1 MiB files BASE-0001.rsrec, ... with none left from an earlier run.
RecordingConfig ringOf(const std::string& base, int files) {
  RecordingConfig c;
  c.path = base + ".rsrec";
  c.maxMb = 1;
  c.files = files;
  for (const auto& f : filesStartingWith(base + "-")) std::filesystem::remove(f);
  return c;
}
}  // namespace

TEST(Recorder, ARingKeepsTheNewestFilesEachReadableOnItsOwn) {
  const std::string base = tempPath("ring");
  const RecordingConfig c = ringOf(base, 3);
  Recorder rec(c, "nao1");
  Cycle cy;
  // 40 cycles of a 150 KiB frame and a perception record: ~6 MiB, six 1 MiB files' worth.
  rec.start();
  for (int i = 0; i < 40; ++i) {
    cy.perception.cycles = static_cast<std::uint64_t>(i);
    rec.perceptionTick(cy.tick());
  }
  rec.stop();
  const RecorderStats s = rec.stats();
  EXPECT_EQ(s.dropped, 0u);
  EXPECT_EQ(s.capped, 0u);  // a full file is followed by the next one, nothing is lost to the cap
  EXPECT_GE(s.files, 5u);
  const std::vector<std::filesystem::path> kept = filesStartingWith(base + "-");
  ASSERT_EQ(kept.size(), 3u) << "record.files=3";
  EXPECT_EQ(s.deleted + 3u, s.files);
  EXPECT_EQ(kept.back().string(), s.path);
  // The newest three: consecutive numbers, the last ones there were.
  std::uint64_t records = 0, perception = 0;
  for (std::size_t k = 0; k < kept.size(); ++k) {
    SCOPED_TRACE(kept[k].string());
    EXPECT_LE(std::filesystem::file_size(kept[k]), 1u << 20);
    RecordingReader r(kept[k].string());  // its own magic and header
    ASSERT_TRUE(r.header().contains("ring"));
    EXPECT_EQ(r.header()["ring"]["files"], 3);
    EXPECT_EQ(r.header()["ring"]["index"].get<std::uint64_t>(), s.files - 2 + k) << r.header().dump();
    char expected[32];
    std::snprintf(expected, sizeof expected, "-%04llu.rsrec",
                  static_cast<unsigned long long>(r.header()["ring"]["index"].get<std::uint64_t>()));
    EXPECT_EQ(kept[k].string(), base + expected);
    std::uint64_t n = 0;
    while (auto x = r.next()) {  // to its end without damage
      ++n;
      perception += x->type == "perception";
    }
    EXPECT_GT(n, 0u);
    records += n;
  }
  EXPECT_LT(records, s.records);  // the oldest files' records are gone
  EXPECT_GE(perception, 10u);     // ~3 MiB of 150 KiB frames with their cycles
  // The newest file ends with the last cycle.
  {
    RecordingReader r(s.path);
    std::uint64_t last = 0;
    while (auto x = r.next())
      if (x->type == "perception") last = x->body.value("cycle", std::uint64_t{0});
    EXPECT_EQ(last, 39u);
  }
  for (const auto& f : kept) std::filesystem::remove(f);
}

TEST(Recorder, ARingGoesOnAfterTheFilesARunBeforeLeft) {
  const std::string base = tempPath("ring2");
  const RecordingConfig c = ringOf(base, 2);
  {
    // A run before this one left -0007 and -0008, and a file that is not the ring's.
    Recorder before(c, "nao1");
    for (const char* n : {"-0007.rsrec", "-0008.rsrec", "-notes.rsrec"}) std::ofstream(base + n) << "x";
  }
  Recorder rec(c, "nao1");
  Cycle cy;
  rec.start();
  EXPECT_EQ(rec.stats().path, base + "-0009.rsrec");
  rec.perceptionTick(cy.tick());
  rec.stop();
  const auto kept = filesStartingWith(base + "-");
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept[0].string(), base + "-0008.rsrec");  // -0007 deleted: two files of the ring
  EXPECT_EQ(kept[1].string(), base + "-0009.rsrec");
  EXPECT_EQ(kept[2].string(), base + "-notes.rsrec");  // not the ring's: left alone
  EXPECT_EQ(rec.stats().deleted, 1u);
  for (const auto& f : kept) std::filesystem::remove(f);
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
