#include "gamecontroller/GameControllerConfig.hpp"

#include <stdexcept>
#include <tuple>

#include "gamecontroller/GameControlV18.hpp"
#include "gamecontroller/GameControlV7.hpp"
#include "transmitter/UdpSocket.hpp"
#include "utils/options.hpp"

namespace po = boost::program_options;

namespace gc {
namespace {

const GameControllerConfig kDefaults{};

template <typename T>
T rangeAs(long v, long lo, long hi, const std::string& key) {
  return static_cast<T>(options::inRange(v, lo, hi, key));
}

}  // namespace

std::uint16_t GameControllerConfig::effectiveReturnPort() const {
  if (returnPort != 0) return returnPort;
  return version == static_cast<int>(v7::kVersion) ? 3838 : 3939;
}

void addGameControllerOptions(po::options_description& options) {
  const GameControllerConfig& d = kDefaults;
  options.add_options()
      ("gamecontroller.connect", po::value<bool>()->default_value(d.connect),
       "listen for a GameController (false: play the fallback game below)")
      ("gamecontroller.version", po::value<int>()->default_value(d.version),
       "RoboCupGameControlData version: 7 (2010) or 18 (today's GameController)")
      ("gamecontroller.address", po::value<std::string>()->default_value(d.bindAddress),
       "local address to receive GameController packets on")
      ("gamecontroller.accept", po::value<std::string>()->default_value("0.0.0.0/0"),
       "address or subnet (a.b.c.d[/n]) GameController packets are accepted from")
      ("gamecontroller.port", po::value<int>()->default_value(d.port),
       "UDP port of the GameController broadcasts")
      ("gamecontroller.returnport", po::value<int>()->default_value(d.returnPort),
       "UDP port of the GameController's return packets (0: 3838 for v7, 3939 for v18)")
      ("gamecontroller.timeout", po::value<int>()->default_value(static_cast<int>(d.timeoutUs / 1000)),
       "ms of silence after which the GameController is lost and another may be latched on")
      ("gamecontroller.manualhold", po::value<int>()->default_value(static_cast<int>(d.manualHoldUs / 1000)),
       "ms a chest-button penalise/unpenalise holds before the GameController must confirm it")
      ("gamecontroller.statusrate", po::value<double>()->default_value(d.statusRateHz),
       "Hz of return packets while a GameController is heard: v7 ALIVE, v18 status (0: none)")
      ("gamecontroller.ourgoal", po::value<std::string>()->default_value("auto"),
       "v7: the goal we defend in the first half when the packet's goal colours are equal "
       "(auto: the blue team's is the blue goal; blue; yellow)")
      ("gamecontroller.penaliseclicks", po::value<int>()->default_value(d.penaliseClicks),
       "chest-button clicks that penalise/unpenalise")
      ("gamecontroller.state", po::value<std::string>()->default_value("INITIAL"),
       "fallback state: INITIAL, READY, SET, PLAYING, FINISHED, STANDBY")
      ("gamecontroller.secondarystate", po::value<std::string>()->default_value("NORMAL"),
       "fallback secondary state: NORMAL, PENALTYSHOOT, OVERTIME, TIMEOUT")
      ("gamecontroller.ourcolour", po::value<std::string>()->default_value("blue"),
       "fallback team colour (blue, red; v18 also yellow, black, white, ...)")
      ("gamecontroller.opponentteam", po::value<int>()->default_value(d.opponentTeam),
       "fallback opponent team number")
      ("gamecontroller.ourscore", po::value<int>()->default_value(d.ourScore), "fallback score")
      ("gamecontroller.opponentscore", po::value<int>()->default_value(d.opponentScore),
       "fallback opponent score")
      ("gamecontroller.firsthalf", po::value<bool>()->default_value(d.firstHalf),
       "fallback: first half")
      ("gamecontroller.kickoffteam", po::value<std::string>()->default_value("red"),
       "fallback kick-off team colour (ours means we kick off)")
      ("gamecontroller.secsremaining", po::value<int>()->default_value(d.secsRemaining),
       "fallback seconds remaining in the half");
}

GameControllerConfig gameControllerConfig(const po::variables_map& vm) {
  GameControllerConfig c;
  c.connect = options::valueOr(vm, "gamecontroller.connect", c.connect);
  c.version = options::valueOr(vm, "gamecontroller.version", c.version);
  c.bindAddress = options::valueOr(vm, "gamecontroller.address", c.bindAddress);
  c.fieldNetwork = options::valueOr(vm, "network.field", c.fieldNetwork);
  std::tie(c.acceptAddress, c.acceptMask) =
      parseSubnet(options::valueOr<std::string>(vm, "gamecontroller.accept", "0.0.0.0/0"), "gamecontroller.accept");
  c.port = rangeAs<std::uint16_t>(options::valueOr(vm, "gamecontroller.port", int{c.port}), 1, 65535,
                                  "gamecontroller.port");
  c.returnPort = rangeAs<std::uint16_t>(options::valueOr(vm, "gamecontroller.returnport", int{c.returnPort}), 0,
                                        65535, "gamecontroller.returnport");
  c.timeoutUs = 1000 * rangeAs<long>(options::valueOr(vm, "gamecontroller.timeout", 3000), 100, 600000,
                                     "gamecontroller.timeout");
  c.manualHoldUs = 1000 * rangeAs<long>(options::valueOr(vm, "gamecontroller.manualhold", 2000), 0, 600000,
                                        "gamecontroller.manualhold");
  c.statusRateHz = options::valueOr(vm, "gamecontroller.statusrate", c.statusRateHz);
  c.penaliseClicks = options::valueOr(vm, "gamecontroller.penaliseclicks", c.penaliseClicks);
  c.teamNumber = rangeAs<std::uint8_t>(options::integerOr(vm, "player.team", c.teamNumber), 0, 255,
                                       "player.team");
  c.playerNumber = rangeAs<std::uint8_t>(options::integerOr(vm, "player.number", c.playerNumber), 1, 255,
                                         "player.number");

  const std::string state = options::valueOr<std::string>(vm, "gamecontroller.state", "INITIAL");
  if (auto s = gameStateFromName(state)) c.state = *s;
  else throw std::invalid_argument("gamecontroller.state: '" + state +
                                   "' is not INITIAL, READY, SET, PLAYING, FINISHED or STANDBY");
  const std::string secondary = options::valueOr<std::string>(vm, "gamecontroller.secondarystate", "NORMAL");
  if (auto p = gamePhaseFromName(secondary)) c.secondaryState = *p;
  else throw std::invalid_argument("gamecontroller.secondarystate: '" + secondary +
                                   "' is not NORMAL, PENALTYSHOOT, OVERTIME or TIMEOUT");
  const std::string colour = options::valueOr<std::string>(vm, "gamecontroller.ourcolour", "blue");
  if (auto t = teamColourFromName(colour)) c.ourColour = *t;
  else throw std::invalid_argument("gamecontroller.ourcolour: '" + colour + "' is not a team colour");
  const std::string kickoff = options::valueOr<std::string>(vm, "gamecontroller.kickoffteam", "red");
  if (auto t = teamColourFromName(kickoff)) c.kickoffTeam = *t;
  else throw std::invalid_argument("gamecontroller.kickoffteam: '" + kickoff + "' is not a team colour");
  c.opponentTeam = rangeAs<std::uint8_t>(options::valueOr(vm, "gamecontroller.opponentteam", 1), 0, 255,
                                         "gamecontroller.opponentteam");
  c.ourScore = rangeAs<std::uint8_t>(options::valueOr(vm, "gamecontroller.ourscore", 0), 0, 255,
                                     "gamecontroller.ourscore");
  c.opponentScore = rangeAs<std::uint8_t>(options::valueOr(vm, "gamecontroller.opponentscore", 0), 0, 255,
                                          "gamecontroller.opponentscore");
  c.firstHalf = options::valueOr(vm, "gamecontroller.firsthalf", c.firstHalf);
  const std::string goal = options::valueOr<std::string>(vm, "gamecontroller.ourgoal", "auto");
  if (goal == "auto") c.ourGoal = GameControllerConfig::OurGoal::Auto;
  else if (goal == "blue") c.ourGoal = GameControllerConfig::OurGoal::Blue;
  else if (goal == "yellow") c.ourGoal = GameControllerConfig::OurGoal::Yellow;
  else throw std::invalid_argument("gamecontroller.ourgoal: '" + goal + "' is not auto, blue or yellow");
  c.secsRemaining = rangeAs<std::int32_t>(options::valueOr(vm, "gamecontroller.secsremaining", 600), 0, 100000,
                                          "gamecontroller.secsremaining");
  validate(c);
  return c;
}

void validate(const GameControllerConfig& c) {
  if (c.version != static_cast<int>(v7::kVersion) && c.version != v18::kVersion)
    throw std::invalid_argument("gamecontroller.version: " + std::to_string(c.version) +
                                " is not a supported protocol version (7 or 18)");
  // port 0 (any free port) is allowed here for tests; the option itself must be 1..65535.
  const std::size_t maxPlayers =
      c.version == static_cast<int>(v7::kVersion) ? v7::kMaxPlayers : v18::kMaxPlayers;
  if (c.playerNumber < 1 || c.playerNumber > maxPlayers)
    throw std::invalid_argument("player.number: " + std::to_string(c.playerNumber) +
                                " is outside 1.." + std::to_string(maxPlayers) +
                                " of GameController version " + std::to_string(c.version));
  if (c.version == static_cast<int>(v7::kVersion) &&
      (c.ourColour > TeamColour::Red || c.kickoffTeam > TeamColour::Red))
    throw std::invalid_argument(
        "gamecontroller.ourcolour/kickoffteam: version 7 knows only blue and red");
  if (!(c.statusRateHz >= 0 && c.statusRateHz <= 50))
    throw std::invalid_argument("gamecontroller.statusrate: " + std::to_string(c.statusRateHz) +
                                " is outside 0..50 Hz");
  if (c.penaliseClicks < 1 || c.penaliseClicks > 9)
    throw std::invalid_argument("gamecontroller.penaliseclicks: " +
                                std::to_string(c.penaliseClicks) + " is outside 1..9");
  if (c.timeoutUs <= 0) throw std::invalid_argument("gamecontroller.timeout: must be positive");
}

GameInfo fallbackGameInfo(const GameControllerConfig& c) {
  GameInfo g;
  g.source = Source::Fallback;
  g.protocolVersion = c.version;
  g.state = c.state;
  g.phase = c.secondaryState;
  g.firstHalf = c.firstHalf;
  g.kickoff = c.kickoffTeam == c.ourColour ? Kickoff::Us : Kickoff::Them;
  g.secsRemaining = c.secsRemaining;
  g.ourTeam = c.teamNumber;
  g.opponentTeam = c.opponentTeam;
  g.ourColour = c.ourColour;
  g.opponentColour = c.ourColour == TeamColour::Blue ? TeamColour::Red : TeamColour::Blue;
  if (c.version == static_cast<int>(v7::kVersion))
    g.ourGoalColour = configuredGoalColour(c, c.ourColour, c.firstHalf);
  g.ourScore = c.ourScore;
  g.opponentScore = c.opponentScore;
  return g;
}

std::pair<std::uint32_t, std::uint32_t> parseSubnet(const std::string& text, const std::string& key) {
  const auto slash = text.find('/');
  const std::uint32_t address = net::parseIPv4(text.substr(0, slash), key);
  int bits = 32;
  if (slash != std::string::npos) {
    const std::string b = text.substr(slash + 1);
    std::size_t used = 0;
    try {
      bits = std::stoi(b, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (b.empty() || used != b.size() || bits < 0 || bits > 32)
      throw std::invalid_argument(key + ": '" + text + "' is not an address or a.b.c.d/n with n 0..32");
  }
  const std::uint32_t mask = bits == 0 ? 0 : ~std::uint32_t{0} << (32 - bits);
  return {address & mask, mask};
}

GoalColour configuredGoalColour(const GameControllerConfig& c, TeamColour ourColour, bool firstHalf) {
  // Assumed (unsure): in the 2010 GameController's default pairing the blue team defends the
  // blue goal in the first half; gamecontroller.ourgoal overrides it.
  bool blue = ourColour == TeamColour::Blue;
  if (c.ourGoal == GameControllerConfig::OurGoal::Blue) blue = true;
  if (c.ourGoal == GameControllerConfig::OurGoal::Yellow) blue = false;
  if (!firstHalf) blue = !blue;
  return blue ? GoalColour::Blue : GoalColour::Yellow;
}

}  // namespace gc
