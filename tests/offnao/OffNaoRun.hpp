// Runs the offnao app under Xvfb (with_xvfb.sh: a server of its own on a free display number) for
// the screenshot tests,
// and reads back its PNGs with Qt (no display needed for that).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <QColor>
#include <QImage>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace offnao::test {

inline bool haveXvfb() { return std::system("command -v Xvfb >/dev/null 2>&1") == 0; }

struct Run {
  int status = -1;
  std::string output;
};

// `args` go to offnao as they are (the tests' paths have no spaces or quotes).
inline Run runOffnao(const std::string& args) {
  // Qt and the X libraries keep a few allocations until exit: LeakSanitizer (ASan builds) is told
  // about those libraries only (tests/offnao/qt-lsan.supp), the app's own leaks still count.
  // ThreadSanitizer (TSan builds) likewise about Qt's own threads (tests/offnao/qt-tsan.supp).
  const std::string cmd = "LSAN_OPTIONS=suppressions=" SOURCE_DIR "/tests/offnao/qt-lsan.supp:print_suppressions=0 "
                          "TSAN_OPTIONS=suppressions=" SOURCE_DIR "/tests/offnao/qt-tsan.supp:print_suppressions=0 "
                          SOURCE_DIR "/tests/offnao/with_xvfb.sh " OFFNAO_PATH " " + args + " 2>&1";
  Run r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

inline std::string tempDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("offnao-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

inline bool isRgb(const QImage& im, int x, int y, std::uint32_t rgb) {
  if (x < 0 || y < 0 || x >= im.width() || y >= im.height()) return false;
  return (im.pixel(x, y) & 0xFFFFFFu) == rgb;
}

// Centroid of the pixels of exactly this colour; count 0 if none.
struct Centroid {
  double x = 0, y = 0;
  long count = 0;
};
inline Centroid centroidOf(const QImage& im, std::uint32_t rgb) {
  Centroid c;
  for (int y = 0; y < im.height(); ++y)
    for (int x = 0; x < im.width(); ++x)
      if (isRgb(im, x, y, rgb)) {
        c.x += x;
        c.y += y;
        ++c.count;
      }
  if (c.count) c.x /= static_cast<double>(c.count), c.y /= static_cast<double>(c.count);
  return c;
}

}  // namespace offnao::test
