// Blackboard sections: snapshots stay consistent under concurrent writes (run under TSan too),
// and a second writing thread is refused.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <thread>
#include <vector>

#include "blackboard/Blackboard.hpp"

namespace {
struct Wide {  // large enough that a torn copy would show
  std::array<std::uint64_t, 64> v{};
};
}  // namespace

TEST(Blackboard, SnapshotsAreConsistentUnderConcurrentWrites) {
  Section<Wide> section("wide");
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> torn{0}, reads{0};
  std::thread writer([&] {
    Wide w;
    // Write until the readers have overlapped with plenty of writes (bounded, for a slow box).
    for (std::uint64_t i = 1; i <= 20000 || (reads < 3000 && i < 5'000'000); ++i) {
      w.v.fill(i);
      section.write(w);
    }
    stop = true;
  });
  std::vector<std::thread> readers;
  for (int r = 0; r < 3; ++r)
    readers.emplace_back([&] {
      std::uint64_t last = 0;
      while (!stop) {
        const auto [w, version] = section.readVersioned();
        for (std::uint64_t x : w.v)
          if (x != w.v[0]) ++torn;
        if (w.v[0] != version) ++torn;  // the version counts the writes it reflects
        if (w.v[0] < last) ++torn;      // never goes back in time
        last = w.v[0];
        ++reads;
      }
    });
  writer.join();
  for (auto& t : readers) t.join();
  EXPECT_EQ(torn.load(), 0u);
  EXPECT_GE(reads.load(), 3000u);
  EXPECT_GE(section.read().v[0], 20000u);
}

TEST(Blackboard, ASecondWriterThreadIsRefused) {
  Section<int> section("motion");
  section.write(1);
  std::string error;
  std::thread other([&] {
    try {
      section.write(2);
    } catch (const std::logic_error& e) {
      error = e.what();
    }
  });
  other.join();
  EXPECT_NE(error.find("'motion'"), std::string::npos) << error;
  EXPECT_EQ(section.read(), 1);
  section.write(3);  // the owner still may
  EXPECT_EQ(section.read(), 3);
}

TEST(Blackboard, WriterCanBeHandedOver) {
  Section<int> section("x");
  section.write(1);
  section.releaseWriter();
  std::thread([&] { section.write(2); }).join();
  EXPECT_EQ(section.read(), 2);
}

TEST(Blackboard, ReadersNeverWrite) {
  Blackboard bb;
  std::thread([&] {
    for (int i = 0; i < 10; ++i) static_cast<void>(bb.motion.read());
  }).join();
  bb.motion.write(MotionBlackboard{});  // reading claimed nothing: this thread may write
  EXPECT_EQ(bb.motion.version(), 1u);
}
