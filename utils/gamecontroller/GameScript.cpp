#include "GameScript.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "gamecontroller/GameControlV18.hpp"
#include "gamecontroller/GameControlV7.hpp"
#include "utils/LineTokenizer.hpp"
#include "utils/LoadFile.hpp"

namespace gcsim {
namespace {

bool equalsNoCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(a[i])) != std::toupper(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

class LineParser {
 public:
  explicit LineParser(const text::LineTokenizer& line) : where_(line.error("")) {}

  [[noreturn]] void fail(const std::string& what) const { throw ScriptError(where_ + what); }

  long integer(std::string_view s, long lo, long hi, const char* what) const {
    long v = 0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size())
      fail(std::string(what) + " '" + std::string(s) + "' is not a whole number");
    if (v < lo || v > hi)
      fail(std::string(what) + " " + std::to_string(v) + " is outside " + std::to_string(lo) + ".." +
           std::to_string(hi));
    return v;
  }

  double seconds(std::string_view s, const char* what) const {
    // from_chars for double is in GCC 11+; strtod needs a terminated copy.
    const std::string copy(s);
    char* end = nullptr;
    const double v = std::strtod(copy.c_str(), &end);
    if (copy.empty() || end != copy.c_str() + copy.size() || !std::isfinite(v) || v < 0 || v > 1e6)
      fail(std::string(what) + " '" + copy + "' is not a number of seconds in 0..1000000");
    return v;
  }

 private:
  std::string where_;
};

bool isPenaltyName(std::string_view s, int version) {
  for (int code = 1; code < 16; ++code)
    if (equalsNoCase(gc::penaltyName(version, static_cast<std::uint16_t>(code)), s) &&
        !equalsNoCase(s, "UNKNOWN"))
      return true;
  return false;
}


}  // namespace

int penaltyCode(std::string_view s, int version) {
  for (int code = 1; code < 16; ++code)
    if (!equalsNoCase(s, "UNKNOWN") &&
        equalsNoCase(gc::penaltyName(version, static_cast<std::uint16_t>(code)), s))
      return code;
  return -1;
}

GameScript parseGameScript(std::string_view text, const std::string& source) {
  GameScript script;
  script.source = source;
  double clock = 0;
  std::vector<int> teams;  // declared team numbers
  bool ended = false;
  text::LineTokenizer lines(text, source);  // '#' comments, blank lines skipped
  while (lines.next()) {
    const int lineNo = lines.number();
    std::vector<std::string_view> w = lines.words();
    LineParser lp(lines);
    if (ended) lp.fail("nothing may follow 'end'");

    if (equalsNoCase(w[0], "at")) {
      if (w.size() < 2) lp.fail("'at' needs a time in seconds");
      const double t = lp.seconds(w[1], "time");
      if (t < clock) lp.fail("time " + std::string(w[1]) + " s is before the previous command's");
      clock = t;
      w.erase(w.begin(), w.begin() + 2);
      if (w.empty()) continue;
    }
    if (equalsNoCase(w[0], "wait")) {
      if (w.size() != 2) lp.fail("'wait' needs exactly one time in seconds");
      clock += lp.seconds(w[1], "wait");
      continue;
    }

    ScriptCommand c;
    std::string joined;
    for (auto s : w) joined += (joined.empty() ? "" : " ") + std::string(s);
    c.text = joined;
    const std::string_view cmd = w[0];
    auto args = [&](std::size_t lo, std::size_t hi, const char* usage) {
      if (w.size() - 1 < lo || w.size() - 1 > hi) lp.fail("usage: " + std::string(usage));
    };
    auto teamArg = [&](std::string_view s) {
      const int t = static_cast<int>(lp.integer(s, 0, 255, "team"));
      if (std::find(teams.begin(), teams.end(), t) == teams.end())
        lp.fail("team " + std::to_string(t) + " is not one of the 'teams' of this script");
      return t;
    };
    auto playerArg = [&](std::string_view s) {
      return static_cast<int>(lp.integer(s, 1, static_cast<long>(kMaxPlayers), "player"));
    };
    // A value by its name (gc::gameStateFromName and the like), or the error naming it.
    auto namedArg = [&](auto fromName, std::string_view s, const char* what) {
      const auto v = fromName(s);
      if (!v) lp.fail("unknown " + std::string(what) + " '" + std::string(s) + "'");
      return *v;
    };

    if (equalsNoCase(cmd, "teams")) {
      args(2, 2, "teams <blue team> <red team>");
      c.kind = ScriptCommand::Teams;
      c.team = static_cast<int>(lp.integer(w[1], 0, 255, "team"));
      c.team2 = static_cast<int>(lp.integer(w[2], 0, 255, "team"));
      if (c.team == c.team2) lp.fail("the two teams must have different numbers");
      teams = {c.team, c.team2};
    } else if (equalsNoCase(cmd, "players")) {
      args(1, 1, "players <n>");
      c.kind = ScriptCommand::Players;
      c.number = static_cast<int>(lp.integer(w[1], 1, static_cast<long>(kMaxPlayers), "players"));
    } else if (equalsNoCase(cmd, "state")) {
      args(1, 1, "state INITIAL|READY|SET|PLAYING|FINISHED|STANDBY");
      c.kind = ScriptCommand::State;
      c.state = namedArg(gc::gameStateFromName, w[1], "state");
    } else if (equalsNoCase(cmd, "secondary")) {
      args(1, 1, "secondary NORMAL|PENALTYSHOOT|OVERTIME|TIMEOUT");
      c.kind = ScriptCommand::Secondary;
      c.phase = namedArg(gc::gamePhaseFromName, w[1], "secondary state");
    } else if (equalsNoCase(cmd, "setplay")) {
      args(1, 2, "setplay <set play> [<team>]");
      c.kind = ScriptCommand::SetPlayCmd;
      c.setPlay = namedArg(gc::setPlayFromName, w[1], "set play");
      if (w.size() == 3) {
        c.team = teamArg(w[2]);
        c.flag = true;
      } else if (c.setPlay != gc::SetPlay::None) {
        lp.fail("a set play needs the team that takes it");
      }
    } else if (equalsNoCase(cmd, "kickoff")) {
      args(1, 1, "kickoff <team>|DROPBALL");
      c.kind = ScriptCommand::Kickoff;
      if (equalsNoCase(w[1], "DROPBALL")) c.flag = true;
      else c.team = teamArg(w[1]);
    } else if (equalsNoCase(cmd, "goal")) {
      args(1, 1, "goal <team>");
      c.kind = ScriptCommand::Goal;
      c.team = teamArg(w[1]);
    } else if (equalsNoCase(cmd, "score")) {
      args(2, 2, "score <team> <n>");
      c.kind = ScriptCommand::Score;
      c.team = teamArg(w[1]);
      c.number = static_cast<int>(lp.integer(w[2], 0, 255, "score"));
    } else if (equalsNoCase(cmd, "half")) {
      args(1, 1, "half first|second");
      c.kind = ScriptCommand::Half;
      if (equalsNoCase(w[1], "first")) c.flag = true;
      else if (equalsNoCase(w[1], "second")) c.flag = false;
      else lp.fail("half is 'first' or 'second', not '" + std::string(w[1]) + "'");
    } else if (equalsNoCase(cmd, "secs")) {
      args(1, 1, "secs <n>");
      c.kind = ScriptCommand::Secs;
      c.number = static_cast<int>(lp.integer(w[1], 0, 32767, "seconds"));
    } else if (equalsNoCase(cmd, "secondarytime")) {
      args(1, 1, "secondarytime <n>");
      c.kind = ScriptCommand::SecondaryTime;
      c.number = static_cast<int>(lp.integer(w[1], 0, 32767, "seconds"));
    } else if (equalsNoCase(cmd, "penalise") || equalsNoCase(cmd, "penalize")) {
      args(3, 4, "penalise <team> <player> <penalty> [<secs>]");
      c.kind = ScriptCommand::Penalise;
      c.team = teamArg(w[1]);
      c.player = playerArg(w[2]);
      int code = -1;
      const auto [p, ec] = std::from_chars(w[3].data(), w[3].data() + w[3].size(), code);
      if (ec == std::errc() && p == w[3].data() + w[3].size() && code >= 1 && code <= 255) {
        c.number = code;
      } else if (isPenaltyName(w[3], 7) || isPenaltyName(w[3], 18)) {
        c.number = -1;  // resolved for the version played
        c.penalty = std::string(w[3]);
      } else {
        lp.fail("'" + std::string(w[3]) + "' is not a penalty (a name or 1..255)");
      }
      if (w.size() == 5) c.seconds = lp.seconds(w[4], "penalty time");
    } else if (equalsNoCase(cmd, "unpenalise") || equalsNoCase(cmd, "unpenalize")) {
      args(2, 2, "unpenalise <team> <player>");
      c.kind = ScriptCommand::Unpenalise;
      c.team = teamArg(w[1]);
      c.player = playerArg(w[2]);
    } else if (equalsNoCase(cmd, "colour") || equalsNoCase(cmd, "color")) {
      args(2, 2, "colour <team> <colour>");
      c.kind = ScriptCommand::Colour;
      c.team = teamArg(w[1]);
      auto col = gc::teamColourFromName(w[2]);
      if (!col) lp.fail("unknown colour '" + std::string(w[2]) + "'");
      c.colour = *col;
    } else if (equalsNoCase(cmd, "goalkeeper")) {
      args(2, 2, "goalkeeper <team> <player>");
      c.kind = ScriptCommand::Goalkeeper;
      c.team = teamArg(w[1]);
      c.player = playerArg(w[2]);
    } else if (equalsNoCase(cmd, "end")) {
      args(0, 0, "end");
      c.kind = ScriptCommand::End;
      ended = true;
    } else {
      lp.fail("unknown command '" + std::string(cmd) + "'");
    }
    script.events.push_back(ScriptEvent{clock, lineNo, std::move(c)});
  }
  return script;
}

GameScript loadGameScript(const std::string& path) {
  return rsfile::loadAs<ScriptError>(path, rsfile::kConfigMaxBytes, "game script", parseGameScript);
}

void resolvePenalties(GameScript& script, int version) {
  for (ScriptEvent& e : script.events) {
    ScriptCommand& c = e.command;
    if (c.kind != ScriptCommand::Penalise || c.penalty.empty()) continue;
    c.number = penaltyCode(c.penalty, version);
    if (c.number < 0)
      throw ScriptError(script.source + ":" + std::to_string(e.line) + ": penalty '" + c.penalty +
                        "' does not exist in version " + std::to_string(version));
  }
}

void apply(const ScriptCommand& c, GameModel& g) {
  TeamModel* t = g.team(c.team);
  switch (c.kind) {
    case ScriptCommand::Teams: {
      const gc::TeamColour a = g.teams[0].colour, b = g.teams[1].colour;
      g.teams = {};
      g.teams[0].number = static_cast<std::uint8_t>(c.team);
      g.teams[0].colour = a;
      g.teams[1].number = static_cast<std::uint8_t>(c.team2);
      g.teams[1].colour = b;
      g.kickingTeam = c.team;
      break;
    }
    case ScriptCommand::Players: g.playersPerTeam = static_cast<std::uint8_t>(c.number); break;
    case ScriptCommand::State: g.state = c.state; break;
    case ScriptCommand::Secondary: g.phase = c.phase; break;
    case ScriptCommand::SetPlayCmd:
      g.setPlay = c.setPlay;
      if (c.flag) g.kickingTeam = c.team;
      break;
    case ScriptCommand::Kickoff: g.kickingTeam = c.flag ? -1 : c.team; break;
    case ScriptCommand::Goal:
      if (t && t->score < 255) ++t->score;
      break;
    case ScriptCommand::Score:
      if (t) t->score = static_cast<std::uint8_t>(c.number);
      break;
    case ScriptCommand::Half:
      if (g.firstHalf && !c.flag) g.swapSlots();  // as the 2013 GameController does
      g.firstHalf = c.flag;
      break;
    case ScriptCommand::Secs: g.secsRemaining = c.number; break;
    case ScriptCommand::SecondaryTime: g.secondaryTime = c.number; break;
    case ScriptCommand::Penalise:
      if (t && c.number > 0)
        t->players[static_cast<std::size_t>(c.player - 1)] =
            PlayerModel{static_cast<std::uint16_t>(c.number), c.seconds, c.seconds > 0};
      break;
    case ScriptCommand::Unpenalise:
      if (t) t->players[static_cast<std::size_t>(c.player - 1)] = PlayerModel{};
      break;
    case ScriptCommand::Colour:
      if (t) t->colour = c.colour;
      break;
    case ScriptCommand::Goalkeeper:
      if (t) t->goalkeeper = static_cast<std::uint8_t>(c.player);
      break;
    case ScriptCommand::End: break;
  }
}

}  // namespace gcsim
