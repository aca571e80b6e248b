#include "Scenario.hpp"

#include "utils/text.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include "utils/LineTokenizer.hpp"
#include "utils/LoadFile.hpp"

namespace sim {

namespace {

using text::trim;

std::vector<std::string> words(const std::string& s) {
  const auto w = text::words(s);
  return {w.begin(), w.end()};
}

class Parser {
 public:
  Parser(const std::string& path) : path_(path) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw ScenarioError(path_ + ":" + std::to_string(line_) + ": " + what);
  }
  void setLine(int l) { line_ = l; }
  int line() const { return line_; }

  double number(const std::string& s, const std::string& what) const {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != s.size() || !std::isfinite(v)) fail("bad number '" + s + "' for " + what);
    return v;
  }
  int integer(const std::string& s, const std::string& what, int lo, int hi) const {
    const double v = number(s, what);
    if (v != std::floor(v) || v < lo || v > hi)
      fail(what + " must be a whole number in " + std::to_string(lo) + ".." + std::to_string(hi) + ", not '" + s + "'");
    return static_cast<int>(v);
  }
  std::vector<double> numbers(const std::string& value, const std::string& what, std::size_t lo, std::size_t hi) const {
    const auto w = words(value);
    if (w.size() < lo || w.size() > hi)
      fail(what + " takes " + (lo == hi ? std::to_string(lo) : std::to_string(lo) + " or " + std::to_string(hi)) +
           " numbers, not " + std::to_string(w.size()));
    std::vector<double> v;
    for (const auto& x : w) v.push_back(number(x, what));
    return v;
  }
  bool boolean(const std::string& s, const std::string& what) const {
    if (s == "on" || s == "true" || s == "yes" || s == "1") return true;
    if (s == "off" || s == "false" || s == "no" || s == "0") return false;
    fail("bad value '" + s + "' for " + what + " (on or off)");
  }

 private:
  std::string path_;
  int line_ = 0;
};

Button buttonNamed(const Parser& p, const std::string& s) {
  if (s == "chest") return Button::Chest;
  if (s == "lfoot_left") return Button::LeftFootLeft;
  if (s == "lfoot_right") return Button::LeftFootRight;
  if (s == "rfoot_left") return Button::RightFootLeft;
  if (s == "rfoot_right") return Button::RightFootRight;
  p.fail("unknown button '" + s + "' (chest, lfoot_left, lfoot_right, rfoot_left, rfoot_right)");
}

}  // namespace

const char* name(ClockMode c) { return c == ClockMode::Lockstep ? "lockstep" : "realtime"; }
const char* name(RunswiftMode m) {
  switch (m) {
    case RunswiftMode::Start: return "start";
    case RunswiftMode::Attach: return "attach";
    case RunswiftMode::None: return "none";
    case RunswiftMode::Button: return "button";
  }
  return "?";
}

const char* name(CameraMode m) {
  switch (m) {
    case CameraMode::Selected: return "on (the selected camera)";
    case CameraMode::Both: return "both";
    case CameraMode::Perfect: return "perfect perception";
  }
  return "?";
}

bool setCameras(Scenario& s, const std::string& word) {
  if (word == "off" || word == "false" || word == "no" || word == "0") s.cameras = false;
  else if (word == "on" || word == "true" || word == "yes" || word == "1") s.cameras = true, s.cameraMode = CameraMode::Selected;
  else if (word == "both") s.cameras = true, s.cameraMode = CameraMode::Both;
  else if (word == "perfect") s.cameras = true, s.cameraMode = CameraMode::Perfect;
  else return false;
  return true;
}

Scenario parseScenario(const std::string& text, const std::string& path) {
  Scenario sc;
  sc.path = path;
  Parser p(path);
  std::string section;
  bool sawBall = false, sawScenario = false;
  text::LineTokenizer lines(text, path);  // '#' comments, blank lines skipped
  while (lines.next()) {
    const int n = lines.number();
    p.setLine(n);
    const std::string line(lines.line());
    if (line.front() == '[') {
      if (line.back() != ']') p.fail("section header without ']': '" + line + "'");
      section = trim(line.substr(1, line.size() - 2));
      if (section == "robot") {
        if (sc.robots.size() == 6) p.fail("at most 6 robots");
        sc.robots.emplace_back();
        sc.robots.back().line = n;
      } else if (section == "ball") {
        if (sawBall) p.fail("a second [ball] section");
        sawBall = true;
      } else if (section == "scenario") {
        if (sawScenario) p.fail("a second [scenario] section");
        sawScenario = true;
      } else if (section == "match") {
        if (sc.match) p.fail("a second [match] section");
        sc.match.emplace();
      } else if (section != "events") {
        p.fail("unknown section [" + section + "] (scenario, robot, ball, events, match)");
      }
      continue;
    }
    if (section.empty()) p.fail("'" + line + "' before any [section]");

    if (section == "events") {
      const auto w = words(line);
      if (w.size() < 3) p.fail("an event is: TIME WHAT ROBOT ... (e.g. '3.0 push 0 4 0'), not '" + line + "'");
      ScenarioEvent e;
      e.line = n;
      e.at = p.number(w[0], "the event time");
      if (e.at < 0) p.fail("the event time must not be negative");
      if (w[1] == "ball") {  // TIME ball X Y [VX VY]: no robot (a shot, a ball put back)
        if (w.size() != 4 && w.size() != 6)
          p.fail("'ball' takes X Y [VX VY] (mm, mm/s), not " + std::to_string(w.size() - 2) + " value(s)");
        e.kind = ScenarioEvent::Kind::Ball;
        e.x = p.number(w[2], "the ball's x");
        e.y = p.number(w[3], "the ball's y");
        if (w.size() == 6) {
          e.vx = p.number(w[4], "the ball's vx");
          e.vy = p.number(w[5], "the ball's vy");
        }
        sc.events.push_back(e);
        continue;
      }
      e.robot = p.integer(w[2], "the event's robot index", 0, 5);
      const std::string& what = w[1];
      auto args = [&](std::size_t lo, std::size_t hi) {
        if (w.size() - 3 < lo || w.size() - 3 > hi)
          p.fail("'" + what + "' takes " + std::to_string(lo) + (lo == hi ? "" : ".." + std::to_string(hi)) +
                 " value(s) after the robot, not " + std::to_string(w.size() - 3));
      };
      if (what == "press") {
        args(2, 2);
        e.kind = ScenarioEvent::Kind::Press;
        e.button = buttonNamed(p, w[3]);
        e.seconds = p.number(w[4], "the press duration");
        if (e.seconds <= 0) p.fail("the press duration must be positive");
      } else if (what == "push") {
        args(2, 3);
        e.kind = ScenarioEvent::Kind::Push;
        for (std::size_t i = 3; i < w.size(); ++i) e.impulse[i - 3] = p.number(w[i], "the push impulse");
      } else if (what == "kill" || what == "term" || what == "limp") {
        args(0, 0);
        e.kind = what == "kill" ? ScenarioEvent::Kind::Kill
                 : what == "term" ? ScenarioEvent::Kind::Term
                                  : ScenarioEvent::Kind::Limp;
      } else if (what == "lift") {
        args(2, 2);
        e.kind = ScenarioEvent::Kind::Lift;
        e.x = p.number(w[3], "the lift's x");
        e.y = p.number(w[4], "the lift's y");
      } else if (what == "place") {
        args(3, 3);
        e.kind = ScenarioEvent::Kind::Place;
        e.x = p.number(w[3], "the place's x");
        e.y = p.number(w[4], "the place's y");
        e.headingDeg = p.number(w[5], "the place's heading");
      } else {
        p.fail("unknown event '" + what + "' (press, push, kill, term, limp, lift, place, ball)");
      }
      sc.events.push_back(e);
      continue;
    }

    const auto eq = line.find('=');
    if (eq == std::string::npos) p.fail("expected 'key = value', not '" + line + "'");
    const std::string key = trim(line.substr(0, eq));
    const std::string value = trim(line.substr(eq + 1));
    if (value.empty() && key != "args") p.fail("no value for '" + key + "'");
    auto unknown = [&] { p.fail("unknown key '" + key + "' in [" + section + "]"); };

    if (section == "scenario") {
      if (key == "duration") {
        sc.duration = p.number(value, "duration");
        // 1e300 used to become 0 cycles (an overflowed conversion) and "run" for 0 s.
        if (!(sc.duration > 0 && sc.duration <= kMaxDurationS))
          p.fail("duration must be positive and at most " + std::to_string(static_cast<long>(kMaxDurationS)) +
                 " (simulated seconds)");
      } else if (key == "clock") {
        if (value == "lockstep") sc.clock = ClockMode::Lockstep;
        else if (value == "realtime") sc.clock = ClockMode::RealTime;
        else p.fail("clock must be lockstep or realtime, not '" + value + "'");
      } else if (key == "cameras") {
        if (!setCameras(sc, value)) p.fail("cameras must be off, on, both or perfect, not '" + value + "'");
      } else if (key == "network") {
        if (value == "loopback") sc.realNetwork = false;
        else if (value == "real") sc.realNetwork = true;
        else p.fail("network must be loopback or real, not '" + value + "'");
      } else if (key == "seed") {
        sc.seed = static_cast<unsigned>(p.integer(value, "seed", 0, 1 << 30));
      } else if (key == "red_team") {
        sc.redTeam = p.integer(value, "red_team", 0, 255);
      } else if (key == "blue_team") {
        sc.blueTeam = p.integer(value, "blue_team", 0, 255);
      } else {
        unknown();
      }
    } else if (section == "robot") {
      ScenarioRobot& r = sc.robots.back();
      if (key == "team") {
        if (value == "red") r.team = Team::Red;
        else if (value == "blue") r.team = Team::Blue;
        else p.fail("team must be red or blue, not '" + value + "'");
      } else if (key == "player") {
        r.player = p.integer(value, "player", 1, 4);
      } else if (key == "pose") {
        const auto v = p.numbers(value, "pose (x mm, y mm, heading deg)", 3, 3);
        r.x = v[0];
        r.y = v[1];
        r.headingDeg = v[2];
      } else if (key == "runswift") {
        if (value == "start") r.runswift = RunswiftMode::Start;
        else if (value == "attach") r.runswift = RunswiftMode::Attach;
        else if (value == "none") r.runswift = RunswiftMode::None;
        else if (value == "button") r.runswift = RunswiftMode::Button;
        else p.fail("runswift must be start, attach, none or button, not '" + value + "'");
      } else if (key == "args") {
        r.args = words(value);
      } else {
        unknown();
      }
    } else if (section == "match") {
      MatchSetup& m = *sc.match;
      MatchRules& r = m.rules;
      auto seconds = [&](double& to, double lo) {
        to = p.number(value, key);
        if (!(to >= lo && to <= kMaxDurationS)) p.fail(key + " must be " + std::to_string(lo) + " .. " +
                                                      std::to_string(kMaxDurationS) + " s");
      };
      if (key == "players") r.playersPerTeam = p.integer(value, "players", 1, 5);
      else if (key == "half") seconds(r.halfS, 1);
      else if (key == "initial") seconds(r.initialS, 0);
      else if (key == "ready") seconds(r.readyS, 0);
      else if (key == "set") seconds(r.setS, 0);
      else if (key == "halftime") seconds(r.halftimeS, 0);
      else if (key == "penalty") seconds(r.penaltyS, 0);
      else if (key == "fallen") seconds(r.fallenS, 1);
      else if (key == "stuck") seconds(r.stuckS, 0);
      else if (key == "gc_version") {
        r.gcVersion = p.integer(value, "gc_version", 7, 18);
        if (r.gcVersion != 7 && r.gcVersion != 18) p.fail("gc_version must be 7 or 18");
      } else if (key == "goals_yellow") r.bothGoalsYellow = p.boolean(value, "goals_yellow");
      else if (key == "gc_port") m.gcPort = static_cast<std::uint16_t>(p.integer(value, "gc_port", 1, 65535));
      else if (key == "team_port") m.teamPort = static_cast<std::uint16_t>(p.integer(value, "team_port", 1, 65535));
      else if (key == "args") m.args = words(value);
      else if (key == "red_args") m.redArgs = words(value);
      else if (key == "blue_args") m.blueArgs = words(value);
      else unknown();
    } else if (section == "ball") {
      if (key == "position") {
        const auto v = p.numbers(value, "ball position (x y mm)", 2, 2);
        sc.ballX = v[0];
        sc.ballY = v[1];
      } else if (key == "velocity") {
        const auto v = p.numbers(value, "ball velocity (vx vy mm/s)", 2, 2);
        sc.ballVx = v[0];
        sc.ballVy = v[1];
      } else {
        unknown();
      }
    }
  }
  if (sc.match) {
    sc.match->rules.redTeam = sc.redTeam;
    sc.match->rules.blueTeam = sc.blueTeam;
    if (!sc.robots.empty())
      throw ScenarioError(path + ": a [match] places its own robots (both teams' line-up): no [robot] sections");
    if (!sc.events.empty())
      throw ScenarioError(path + ": a [match] has no [events] (the referee decides)");
  } else if (sc.robots.empty()) {
    throw ScenarioError(path + ": no [robot] section (a scenario needs 1 to 6 robots)");
  }
  if (!sc.realNetwork)
    for (const ScenarioRobot& r : sc.robots)
      for (const std::string& a : r.args)
        for (const char* key : kNetworkKeys)
          if (a.rfind(std::string("--") + key, 0) == 0)
            throw ScenarioError(path + ":" + std::to_string(r.line) + ": args set " + key +
                                ", but the simulator gives its robots loopback addresses; add "
                                "'network = real' to [scenario] to choose them yourself");
  for (const ScenarioEvent& e : sc.events)
    if (e.kind != ScenarioEvent::Kind::Ball && e.robot >= static_cast<int>(sc.robots.size()))
      throw ScenarioError(path + ":" + std::to_string(e.line) + ": robot " + std::to_string(e.robot) +
                          " does not exist (the scenario has " + std::to_string(sc.robots.size()) + ")");
  for (std::size_t i = 0; i < sc.robots.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (sc.robots[i].team == sc.robots[j].team && sc.robots[i].player == sc.robots[j].player)
        throw ScenarioError(path + ":" + std::to_string(sc.robots[i].line) + ": player " +
                            std::to_string(sc.robots[i].player) + " of this team is already robot " + std::to_string(j));
  std::stable_sort(sc.events.begin(), sc.events.end(),
                   [](const ScenarioEvent& a, const ScenarioEvent& b) { return a.at < b.at; });
  return sc;
}

Scenario loadScenario(const std::string& path) {
  return rsfile::loadAs<ScenarioError>(path, rsfile::kConfigMaxBytes, "scenario", parseScenario);
}

}  // namespace sim
