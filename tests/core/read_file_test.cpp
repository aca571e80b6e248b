// Issue 20 item 5: every file runswift or a tool reads is a regular file under a size limit,
// refused with a clear message otherwise (the colour table reader took /dev/zero and grew until
// the kernel killed it). rsfile (utils/ReadFile.hpp) is the one helper; the readers below are
// checked through their own load functions, so a reader that stops using it fails here.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "motion/generator/PosFile.hpp"
#include "perception/vision/ColourTable.hpp"
#include "utils/ReadFile.hpp"
#include "utils/options.hpp"
#include "../support/ErrorText.hpp"

namespace fs = std::filesystem;

namespace {

class Dir {
 public:
  Dir() : path_(fs::temp_directory_path() / ("rs-readfile-" + std::to_string(::getpid()))) {
    fs::create_directories(path_);
  }
  ~Dir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  // A sparse regular file of `bytes` (no disk space used).
  std::string sparse(const std::string& name, std::uintmax_t bytes) const {
    const fs::path p = path_ / name;
    { std::ofstream(p.string()); }
    fs::resize_file(p, bytes);
    return p.string();
  }

 private:
  fs::path path_;
};

std::string messageOf(const std::function<void()>& f) {
  return testsupport::errorText<std::exception>(f, "(no exception)");
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(ReadFile, ReadsARegularFileAndRefusesEverythingElse) {
  Dir d;
  const std::string ok = (d.path() / "ok.txt").string();
  std::ofstream(ok) << "hello";
  EXPECT_EQ(rsfile::readFile(ok, 5, "test"), "hello");
  EXPECT_FALSE(rsfile::readFileIfExists((d.path() / "absent").string(), 5, "test"));

  std::string m = messageOf([&] { rsfile::readFile(ok, 4, "test"); });
  EXPECT_TRUE(has(m, "test " + ok + ": too large (5 bytes; the limit is 4 bytes)")) << m;
  m = messageOf([&] { rsfile::readFile("/dev/zero", 1u << 20, "colour table"); });
  EXPECT_TRUE(has(m, "colour table /dev/zero: a character device, not a regular file")) << m;
  m = messageOf([&] { rsfile::readFile(d.path().string(), 1u << 20, "test"); });
  EXPECT_TRUE(has(m, "a directory, not a regular file")) << m;
  const std::string fifo = (d.path() / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  m = messageOf([&] { rsfile::readFile(fifo, 1u << 20, "test"); });  // must not block in open()
  EXPECT_TRUE(has(m, "a FIFO, not a regular file")) << m;
  m = messageOf([&] { rsfile::readFile((d.path() / "absent").string(), 1, "test"); });
  EXPECT_TRUE(has(m, "cannot open: No such file or directory")) << m;
  m = messageOf([&] { rsfile::checkFile("/dev/zero", 1, "image"); });
  EXPECT_TRUE(has(m, "image /dev/zero: a character device")) << m;
}

// The readers themselves (on the old code a directory read as empty and a huge file was read
// whole: neither said what was wrong).
TEST(ReadFile, TheColourTablePosFileAndConfigReadersUseTheLimits) {
  Dir d;
  const std::string big = d.sparse("big", 300u << 20);  // larger than every limit here
  std::string m = messageOf([&] { vision::ColourTable::load(big); });
  EXPECT_TRUE(has(m, "colour table " + big + ": too large")) << m;
  m = messageOf([&] { vision::ColourTable::load(d.path().string()); });
  EXPECT_TRUE(has(m, "a directory, not a regular file")) << m;

  m = messageOf([&] { loadPosFile(big); });
  EXPECT_TRUE(has(m, big + ": too large")) << m;
  m = messageOf([&] { loadPosFile(d.path().string()); });
  EXPECT_TRUE(has(m, "a directory, not a regular file")) << m;

  m = messageOf([&] { options::parseIniFile(big); });
  EXPECT_TRUE(has(m, "config file " + big + ": too large")) << m;
  m = messageOf([&] { options::parseIniFile("/dev/zero"); });
  EXPECT_TRUE(has(m, "a character device, not a regular file")) << m;
}
