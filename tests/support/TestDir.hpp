// A fresh folder for the running test: <tmp>/<prefix>-<pid>-<test name>, emptied, with `sub`
// (e.g. "config") created in it. Unique per process and test, so ctest -j runs never share one.
// The fixture removes it in TearDown. One copy for the fixtures that each built the name.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace testsupport {

inline std::filesystem::path freshTestDir(const std::string& prefix, const std::string& sub = "") {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      (prefix + "-" + std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(sub.empty() ? dir : dir / sub);
  return dir;
}

}  // namespace testsupport
