#include "Match.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "transmitter/UdpSocket.hpp"

namespace sim {
namespace {
// Where a lifted robot is held: beside the field, off the carpet's edge, one spot per robot.
constexpr double kLiftYMm = 3000;
constexpr double kGcPeriodS = 0.5;  // the GameController sends twice a second (and on changes)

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
    scenario.robots.push_back(r);
  }
}

Match::Match(const MatchSetup& setup, const FieldGeometry& field, const Scenario& scenario)
    : setup_(setup), referee_(setup.rules, field, lineupViews(scenario)), views_(lineupViews(scenario)) {
  // The GameController on loopback: it broadcasts to every process on this host and takes the
  // robots' return packets on its own address (they bind the broadcast address, so they never
  // see a unicast return packet: the single-host set-up of the README).
  net::UdpSocket::Options o;
  o.bindAddress = "127.0.0.1";
  o.port = setup_.gcPort;
  socket_ = std::make_unique<net::UdpSocket>(o);
  destination_ = net::parseIPv4("127.255.255.255", "match GameController");
}

Match::~Match() = default;

void Match::send(double tS) {
  const std::vector<std::uint8_t> bytes = referee_.game().encode(setup_.rules.gcVersion);
  if (socket_->sendTo(bytes, destination_, setup_.gcPort)) ++sent_;
  nextSendS_ = tS + kGcPeriodS;
}

void Match::cycle(SimWorld& world, double tS) {
  const GroundTruthFrame f = world.groundTruth();
  for (std::size_t i = 0; i < views_.size(); ++i) {
    const ObjectTruth& o = f.objects.at(i);
    views_[i].x = o.x;
    views_[i].y = o.y;
    views_[i].heading = o.heading;
    views_[i].fallen = o.fallen;
  }
  const ObjectTruth& b = f.at("ball");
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
  j["gamecontroller"] = {{"version", setup_.rules.gcVersion}, {"packets_sent", sent_}, {"returns", returns_}};
  json robots = json::array();
  const std::vector<bool> on = online();
  for (std::size_t i = 0; i < views_.size(); ++i)
    robots.push_back({{"robot", i}, {"team", name(views_[i].team)}, {"player", views_[i].player},
                      {"falls", t.falls[i]}, {"penalties", t.penalties[i]}, {"online_at_end", bool(on[i])}});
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
    << t.playingS << " s of PLAYING; GameController v" << setup_.rules.gcVersion << ": " << sent_
    << " packets, " << returns_ << " return packets\n";
  for (const MatchEvent& e : referee_.events())
    if (e.kind == "goal" || e.kind == "penalty" || e.kind == "unpenalised")
      s << "    t = " << e.t << " s: " << e.kind << " " << name(e.team)
        << (e.robot >= 0 ? " robot" + std::to_string(e.robot) : std::string()) << " " << e.detail << "\n";
  const std::vector<bool> on = online();
  for (std::size_t i = 0; i < views_.size(); ++i)
    s << "    robot" << i << " (" << name(views_[i].team) << " " << views_[i].player << "): " << t.falls[i]
      << " fall(s), " << t.penalties[i] << " penalt" << (t.penalties[i] == 1 ? "y" : "ies")
      << (on[i] ? ", online at the GameController" : ", not heard by the GameController") << "\n";
  return s.str();
}

}  // namespace sim
