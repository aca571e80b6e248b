// The lines of runswift's exit summary the process tests read (robot/main.cpp prints them):
// the game line and the per-thread rows. One reader for every test that runs the real binary.
// (std::regex is avoided: GCC 12 warns inside it under ASan, and warnings are errors.)
#pragma once

#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <string>

namespace testsupport {

// "game: PLAYING (GAMECONTROLLER, N GameController packets accepted); team: M packets accepted"
struct GameLine {
  std::string state, source;
  unsigned long long gcPackets = 0, teamPackets = 0;
};
inline std::optional<GameLine> gameLine(const std::string& out) {
  const std::size_t at = out.find("game: ");
  if (at == std::string::npos) return std::nullopt;
  char state[32] = {}, source[32] = {};
  GameLine g;
  if (std::sscanf(out.c_str() + at,
                  "game: %31s (%31[^,], %llu GameController packets accepted); team: %llu packets accepted", state,
                  source, &g.gcPackets, &g.teamPackets) != 4)
    return std::nullopt;
  g.state = state;
  g.source = source;
  return g;
}

// The per-thread rows: "  <thread> ticks rate mean max overruns restarts".
struct ThreadRow {
  unsigned long long ticks = 0, restarts = 0;
};
inline std::map<std::string, ThreadRow> threadRows(const std::string& out) {
  std::map<std::string, ThreadRow> rows;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    char name[32] = {};
    unsigned long long ticks = 0, overruns = 0, restarts = 0;
    double rate = 0, mean = 0;
    long long max = 0;
    if (std::sscanf(line.c_str(), " %31s %llu %lf %lf %lld %llu %llu", name, &ticks, &rate, &mean, &max,
                    &overruns, &restarts) == 7)
      rows[name] = {ticks, restarts};
  }
  return rows;
}

}  // namespace testsupport
