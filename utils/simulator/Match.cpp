#include "Match.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "Png.hpp"
#include "transmitter/TeamPacket.hpp"
#include "transmitter/UdpSocket.hpp"

namespace sim {
namespace {
// Where a lifted robot is held: beside the field, off the carpet's edge, one spot per robot.
constexpr double kLiftYMm = 3000;
constexpr double kGcPeriodS = 0.5;  // the GameController sends twice a second (and on changes)
constexpr double kHeardForS = 1.0;  // a team packet's pose counts this long (the robots send 5 a second)
constexpr float kUnknownVarMm2 = 0.5f * 9000.0f * 9000.0f;  // runswift's "not localised" variance, halved

std::vector<RobotTruthView> lineupViews(const Scenario& s) {
  std::vector<RobotTruthView> v;
  for (const ScenarioRobot& r : s.robots) v.push_back(RobotTruthView{r.team, r.player, r.x, r.y, 0, false});
  return v;
}
}  // namespace

void addMatchLineup(Scenario& scenario, const FieldGeometry& field) {
  if (!scenario.match) return;
  const MatchRules& rules = scenario.match->rules;
  std::vector<RobotTruthView> views;
  for (Team t : {Team::Red, Team::Blue})
    for (int p = 1; p <= rules.playersPerTeam; ++p) views.push_back(RobotTruthView{t, p, 0, 0, 0, false});
  // The line-up is the referee's own manual-placement spots for the first kick-off (the blue
  // team's), as if placed at SET.
  Referee ref(rules, field, views);
  int indexInTeam[2] = {0, 0};
  for (std::size_t i = 0; i < views.size(); ++i) {
    const int ti = views[i].team == Team::Red ? 0 : 1;
    const int idx = views[i].player == 1 ? 0 : indexInTeam[ti]++;
    const RefereeActions::Placement spot = ref.manualSpot(static_cast<int>(i), idx);
    ScenarioRobot r;
    r.team = views[i].team;
    r.player = views[i].player;
    r.x = spot.x;
    r.y = spot.y;
    r.headingDeg = spot.heading * 180 / M_PI;
    r.args = scenario.match->args;
    const auto& own = r.team == Team::Red ? scenario.match->redArgs : scenario.match->blueArgs;
    r.args.insert(r.args.end(), own.begin(), own.end());
    scenario.robots.push_back(r);
  }
}

Match::Match(const MatchSetup& setup, const FieldGeometry& field, double ballRadiusMm, const Scenario& scenario)
    : setup_(setup),
      referee_(setup.rules, field, lineupViews(scenario), ballRadiusMm),
      views_(lineupViews(scenario)),
      field_(field),
      heard_(views_.size()),
      loc_(views_.size()) {
  // The GameController on loopback: it broadcasts to every process on this host and takes the
  // robots' return packets on its own address (they bind the broadcast address, so they never
  // see a unicast return packet: the single-host set-up of the README).
  net::UdpSocket::Options o;
  o.bindAddress = "127.0.0.1";
  o.port = setup_.gcPort;
  socket_ = std::make_unique<net::UdpSocket>(o);
  destination_ = net::parseIPv4("127.255.255.255", "match GameController");
  // The team packets: bound as a robot binds them (the loopback broadcast address, the port
  // shared), so the simulator hears exactly what the robots broadcast to each other.
  net::UdpSocket::Options t;
  t.bindAddress = "127.255.255.255";
  t.port = setup_.teamPort;
  teamSocket_ = std::make_unique<net::UdpSocket>(t);
}

Match::~Match() = default;

void Match::send(double tS) {
  const std::vector<std::uint8_t> bytes = referee_.game().encode(setup_.rules.gcVersion);
  if (socket_->sendTo(bytes, destination_, setup_.gcPort)) ++sent_;
  nextSendS_ = tS + kGcPeriodS;
}

void Match::hearTeam(const SimWorld& world, double tS) {
  while (auto d = teamSocket_->receive(0)) {
    const auto p = teamcomm::decode(d->bytes);
    if (!p) continue;
    for (std::size_t i = 0; i < views_.size(); ++i) {
      const int team = views_[i].team == Team::Red ? setup_.rules.redTeam : setup_.rules.blueTeam;
      if (p->team != team || p->player != views_[i].player) continue;
      Heard& h = heard_[i];
      h.atS = tS;
      h.x = p->pose[0];
      h.y = p->pose[1];
      h.theta = p->pose[2];
      h.converged = p->poseVar[0] < kUnknownVarMm2 && p->poseVar[3] < kUnknownVarMm2;
      ++loc_[i].packets;
      if (h.converged && referee_.game().state == gc::GameState::Playing && !referee_.penalised(static_cast<int>(i))) {
        // runswift's field frame has +x towards the goal its team attacks this half.
        const ObjectTruth o = world.robotTruth(static_cast<int>(i));
        const double sign = referee_.attackSign(views_[i].team);
        loc_[i].sumErrorMm += std::hypot(sign * h.x - o.x, sign * h.y - o.y);
        ++loc_[i].errorSamples;
      }
    }
  }
}

void Match::cycle(SimWorld& world, double tS) {
  for (std::size_t i = 0; i < views_.size(); ++i) {
    const ObjectTruth o = world.robotTruth(static_cast<int>(i));
    views_[i].x = o.x;
    views_[i].y = o.y;
    views_[i].heading = o.heading;
    views_[i].fallen = o.fallen;
  }
  const ObjectTruth b = world.ballTruth();
  const RefereeActions a = referee_.step(tS, BallTruthView{b.x, b.y, b.z}, views_);
  if (a.placeBall) world.placeBall(a.placeBall->first, a.placeBall->second);
  for (int r : a.lift) world.liftRobot(r, -2500 + 700.0 * r, kLiftYMm);
  for (const RefereeActions::Placement& p : a.place) world.placeRobot(p.robot, p.x, p.y, p.heading, standPose(1.0f));

  if (referee_.game().state != lastState_ || tS >= nextSendS_ || !a.lift.empty() || !a.place.empty()) {
    lastState_ = referee_.game().state;
    send(tS);
  }
  while (auto d = socket_->receive(0)) {
    if (referee_.game().applyReturn(d->bytes, setup_.rules.gcVersion)) ++returns_;
  }

  hearTeam(world, tS);
  if (referee_.game().state != gc::GameState::Playing) return;
  const int half = referee_.firstHalf() ? 0 : 1;
  for (std::size_t i = 0; i < views_.size(); ++i) {
    if (referee_.penalised(static_cast<int>(i))) continue;
    LocalisationTally& l = loc_[i];
    l.countedS += 0.01;
    const Heard& h = heard_[i];
    if (h.atS < 0 || tS - h.atS > kHeardForS) continue;
    l.heardS += 0.01;
    const double sign = referee_.attackSign(views_[i].team);
    if (!h.converged) continue;
    if (std::hypot(sign * h.x - views_[i].x, sign * h.y - views_[i].y) <= kLocalisedMm) {
      l.localisedS += 0.01;
      l.localisedHalfS[half] += 0.01;
    } else if (std::hypot(sign * h.x + views_[i].x, sign * h.y + views_[i].y) <= kLocalisedMm) {
      l.mirroredS += 0.01;
    }
  }
  if (cycles_++ % 10 == 0) {  // every 100 ms of PLAYING
    std::vector<PathPoint> row;
    row.push_back({static_cast<float>(b.x), static_cast<float>(b.y)});
    for (std::size_t i = 0; i < views_.size(); ++i)
      row.push_back({static_cast<float>(views_[i].x), static_cast<float>(views_[i].y)});
    paths_[half].push_back(std::move(row));
  }
}

std::vector<std::string> Match::writePathPngs(const std::string& prefix) const {
  constexpr double kMmPerPx = 10;
  const double halfX = field_.length / 2 + field_.borderLength, halfY = field_.width / 2 + field_.borderWidth;
  const int w = static_cast<int>(2 * halfX / kMmPerPx), h = static_cast<int>(2 * halfY / kMmPerPx);
  auto px = [&](double x, double y) {
    return std::pair<int, int>{static_cast<int>((x + halfX) / kMmPerPx), static_cast<int>((halfY - y) / kMmPerPx)};
  };
  std::vector<std::string> files;
  for (int half = 0; half < 2; ++half) {
    if (paths_[half].empty()) continue;
    std::vector<std::uint8_t> rgb(std::size_t(w) * h * 3);
    for (std::size_t i = 0; i < rgb.size(); i += 3) rgb[i] = 30, rgb[i + 1] = 128, rgb[i + 2] = 40;
    auto dot = [&](int x, int y, std::array<std::uint8_t, 3> c, int r = 0) {
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
          std::copy(c.begin(), c.end(), rgb.begin() + (std::size_t(yy) * w + xx) * 3);
        }
    };
    auto line = [&](double x0, double y0, double x1, double y1, std::array<std::uint8_t, 3> c, int r = 0) {
      const auto [ax, ay] = px(x0, y0);
      const auto [bx, by] = px(x1, y1);
      const int n = std::max({std::abs(bx - ax), std::abs(by - ay), 1});
      for (int k = 0; k <= n; ++k) dot(ax + (bx - ax) * k / n, ay + (by - ay) * k / n, c, r);
    };
    const std::array<std::uint8_t, 3> white{240, 240, 240};
    const double L = field_.length / 2, W = field_.width / 2, bx = L - field_.goalBoxLength, by = field_.goalBoxWidth / 2;
    line(-L, -W, L, -W, white);
    line(-L, W, L, W, white);
    line(-L, -W, -L, W, white);
    line(L, -W, L, W, white);
    line(0, -W, 0, W, white);
    for (double sx : {-1.0, 1.0}) {
      line(sx * bx, -by, sx * bx, by, white);
      line(sx * bx, by, sx * L, by, white);
      line(sx * bx, -by, sx * L, -by, white);
      const std::array<std::uint8_t, 3> goal = (sx > 0) == field_.yellowGoalAtPositiveX
                                                   ? std::array<std::uint8_t, 3>{240, 215, 30}
                                                   : std::array<std::uint8_t, 3>{70, 170, 240};
      for (double sy : {-1.0, 1.0}) {
        const auto [gx, gy] = px(sx * field_.goalPostX(), sy * field_.goalWidth / 2);
        dot(gx, gy, goal, 4);
      }
    }
    const double r = field_.centreCircleDiameter / 2;
    for (int k = 0; k < 360; ++k)
      line(r * std::cos(k * M_PI / 180), r * std::sin(k * M_PI / 180), r * std::cos((k + 1) * M_PI / 180),
           r * std::sin((k + 1) * M_PI / 180), white);
    const auto& rows = paths_[half];
    for (std::size_t j = 0; j + 1 < rows[0].size(); ++j) {
      // Robots: red team pink to dark red, blue team light to dark blue, by player.
      const bool red = views_[j].team == Team::Red;
      const std::uint8_t shade = static_cast<std::uint8_t>(255 - 40 * (views_[j].player - 1));
      const std::array<std::uint8_t, 3> c = red ? std::array<std::uint8_t, 3>{shade, 40, 90}
                                                : std::array<std::uint8_t, 3>{20, 60, shade};
      for (std::size_t k = 1; k < rows.size(); ++k)
        line(rows[k - 1][j + 1].x, rows[k - 1][j + 1].y, rows[k][j + 1].x, rows[k][j + 1].y, c, 1);
      const auto [ex, ey] = px(rows.back()[j + 1].x, rows.back()[j + 1].y);
      dot(ex, ey, c, 4);
    }
    for (std::size_t k = 1; k < rows.size(); ++k)
      line(rows[k - 1][0].x, rows[k - 1][0].y, rows[k][0].x, rows[k][0].y, {255, 140, 0}, 1);
    const std::string path = prefix + "-half" + std::to_string(half + 1) + ".png";
    writePng(path, rgb, w, h);
    files.push_back(path);
  }
  return files;
}

std::vector<bool> Match::online() const {
  std::vector<bool> out;
  for (const RobotTruthView& v : views_)
    out.push_back(referee_.game().online(v.team == Team::Red ? setup_.rules.redTeam : setup_.rules.blueTeam, v.player));
  return out;
}

std::string Match::resultsJson(double simulatedSeconds, double wallSeconds) const {
  using nlohmann::json;
  const MatchTally& t = referee_.tally();
  json j;
  j["format"] = "runswift-match-results";
  j["version"] = 1;
  j["teams"] = {{"red", setup_.rules.redTeam}, {"blue", setup_.rules.blueTeam}};
  j["score"] = {{"red", t.score[0]}, {"blue", t.score[1]}};
  j["finished"] = t.finished;
  j["playing_seconds"] = t.playingS;
  j["simulated_seconds"] = simulatedSeconds;
  j["wall_seconds"] = wallSeconds;
  j["possession_seconds"] = {{"red", t.possessionS[0]}, {"blue", t.possessionS[1]}};
  j["localisation_method"] =
      "each robot's newest team packet pose (at most 1 s old, runswift's field frame turned into the "
      "world's by the half's attacking direction) within 300 mm of the ground truth, integrated over the "
      "PLAYING time the robot was not penalised";
  json paths = json::array();
  for (int half = 0; half < 2; ++half) {
    json rows = json::array();
    for (const std::vector<PathPoint>& row : paths_[half]) {
      json r = json::array();
      for (const PathPoint& p : row) r.push_back({std::lround(p.x), std::lround(p.y)});
      rows.push_back(r);
    }
    paths.push_back(rows);
  }
  j["paths"] = {{"period_seconds", 0.1}, {"columns", "ball, then robot0..robotN-1: [x_mm, y_mm]"}, {"halves", paths}};
  j["gamecontroller"] = {{"version", setup_.rules.gcVersion}, {"packets_sent", sent_}, {"returns", returns_}};
  json robots = json::array();
  const std::vector<bool> on = online();
  for (std::size_t i = 0; i < views_.size(); ++i)
    robots.push_back({{"robot", i}, {"team", name(views_[i].team)}, {"player", views_[i].player},
                      {"falls", t.falls[i]}, {"penalties", t.penalties[i]}, {"online_at_end", bool(on[i])},
                      {"localisation",
                       {{"within_mm", kLocalisedMm},
                        {"playing_on_field_seconds", loc_[i].countedS},
                        {"localised_seconds", loc_[i].localisedS},
                        {"localised_seconds_first_half", loc_[i].localisedHalfS[0]},
                        {"localised_seconds_second_half", loc_[i].localisedHalfS[1]},
                        {"mirrored_seconds", loc_[i].mirroredS},
                        {"pose_heard_seconds", loc_[i].heardS},
                        {"team_packets", loc_[i].packets},
                        {"mean_error_mm", loc_[i].errorSamples ? loc_[i].sumErrorMm / loc_[i].errorSamples : -1.0}}}});
  j["robots"] = robots;
  json goals = json::array(), penalties = json::array(), events = json::array();
  for (const MatchEvent& e : referee_.events()) {
    json ev = {{"t", e.t}, {"kind", e.kind}, {"robot", e.robot}, {"team", name(e.team)}, {"detail", e.detail}};
    if (e.kind == "goal") goals.push_back(ev);
    if (e.kind == "penalty") penalties.push_back(ev);
    events.push_back(ev);
  }
  j["goals"] = goals;
  j["penalties"] = penalties;
  j["events"] = events;
  return j.dump(2) + "\n";
}

std::string Match::summaryText() const {
  const MatchTally& t = referee_.tally();
  std::ostringstream s;
  s << "  match: red (team " << setup_.rules.redTeam << ") " << t.score[0] << " : " << t.score[1]
    << " blue (team " << setup_.rules.blueTeam << ")" << (t.finished ? ", finished" : ", not finished") << "; "
    << t.playingS << " s of PLAYING; possession red " << std::lround(t.possessionS[0]) << " s, blue "
    << std::lround(t.possessionS[1]) << " s; GameController v" << setup_.rules.gcVersion << ": " << sent_
    << " packets, " << returns_ << " return packets\n";
  for (const MatchEvent& e : referee_.events())
    if (e.kind == "goal" || e.kind == "penalty" || e.kind == "unpenalised")
      s << "    t = " << e.t << " s: " << e.kind << " " << name(e.team)
        << (e.robot >= 0 ? " robot" + std::to_string(e.robot) : std::string()) << " " << e.detail << "\n";
  const std::vector<bool> on = online();
  for (std::size_t i = 0; i < views_.size(); ++i)
    s << "    robot" << i << " (" << name(views_[i].team) << " " << views_[i].player << "): " << t.falls[i]
      << " fall(s), " << t.penalties[i] << " penalt" << (t.penalties[i] == 1 ? "y" : "ies")
      << (on[i] ? ", online at the GameController" : ", not heard by the GameController")
      << "; localised within 30 cm " << std::lround(loc_[i].localisedS) << " of " << std::lround(loc_[i].countedS)
      << " s on the field"
      << (loc_[i].countedS > 0 ? " (" + std::to_string(std::lround(100 * loc_[i].localisedS / loc_[i].countedS)) + "%)"
                               : std::string())
      << " (halves " << std::lround(loc_[i].localisedHalfS[0]) << " + " << std::lround(loc_[i].localisedHalfS[1])
      << " s), in the mirrored spot " << std::lround(loc_[i].mirroredS) << " s, " << loc_[i].packets << " team packets\n";
  return s.str();
}

}  // namespace sim
