// What a runswift or a libagent.so was built from, readable without running it (issue 19).
//
// nao_sync refuses to upload a libagent/runswift pair that would refuse each other on the robot
// (§3.1: they are separate binaries, uploaded separately). The binaries may be built for the
// Geode and not run on the workstation, so the facts are kept in each binary as plain text
// that `grep -a` finds:
//   "runswift-block-layout v<kLayoutVersion> <sizeof(Block)> bytes"   (the shared block)
//   "commit <sha> (clean tree)" / "(dirty tree)"                       (cmake/BuildCommit.cmake)
// Included by robot/main.cpp (runswift --version) and, through AgentBuildInfo.hpp, by
// libagent/core/AgentEntry.cpp; each translation unit that includes it keeps its own copy.
#pragma once

#include <cstddef>
#include <cstdint>

#include "BuildCommit.hpp"  // generated at every build: RUNSWIFT_BUILD_COMMIT
#include "block/AgentBlock.hpp"

namespace buildinfo {

template <std::size_t N>
struct Text {
  char s[N];
};

constexpr std::size_t decimalDigits(std::uint64_t v) {
  std::size_t n = 1;
  while (v >= 10) {
    v /= 10;
    ++n;
  }
  return n;
}

// "runswift-block-layout v1 2496 bytes" built at compile time from the layout's constants.
template <std::uint32_t Version, std::uint32_t Size>
constexpr auto makeLayoutStamp() {
  constexpr char prefix[] = "runswift-block-layout v";
  constexpr char suffix[] = " bytes";
  constexpr std::size_t n =
      (sizeof(prefix) - 1) + decimalDigits(Version) + 1 + decimalDigits(Size) + sizeof(suffix);
  Text<n> t{};
  std::size_t i = 0;
  for (std::size_t k = 0; k + 1 < sizeof(prefix); ++k) t.s[i++] = prefix[k];
  auto put = [&](std::uint64_t v) {
    std::size_t d = decimalDigits(v);
    for (std::size_t k = d; k-- > 0; v /= 10) t.s[i + k] = static_cast<char>('0' + v % 10);
    i += d;
  };
  put(Version);
  t.s[i++] = ' ';
  put(Size);
  for (std::size_t k = 0; k < sizeof(suffix); ++k) t.s[i++] = suffix[k];  // with the NUL
  return t;
}

// Kept in the binary although nothing may read it but nao_sync (gnu::used).
[[gnu::used]] static constexpr auto kLayoutStamp =
    makeLayoutStamp<agentblock::kLayoutVersion, static_cast<std::uint32_t>(sizeof(agentblock::Block))>();

inline const char* layoutStamp() { return kLayoutStamp.s; }

// "commit <sha> (clean tree)" or "(dirty tree)".
inline const char* commit() { return RUNSWIFT_BUILD_COMMIT; }

}  // namespace buildinfo
