#include "GameControllerSender.hpp"

#include <stdexcept>

#include "GcJson.hpp"
#include "transmitter/UdpSocket.hpp"
#include "utils/time.hpp"

namespace gcsim {

GameControllerSender::GameControllerSender(const SenderOptions& options, GameScript script,
                                           std::function<void(const std::string&)> log)
    : options_(options), script_(std::move(script)), log_(std::move(log)) {
  if (options_.version != 7 && options_.version != 18)
    throw std::invalid_argument("version " + std::to_string(options_.version) + " is not 7 or 18");
  if (!(options_.rateHz > 0 && options_.rateHz <= 100))
    throw std::invalid_argument("rate must be in (0, 100] Hz");
  net::parseIPv4(options_.address, "address");
  resolvePenalties(script_, options_.version);
  game_.bothGoalsYellow = options_.bothGoalsYellow;
  if (options_.version == 7)
    for (const ScriptEvent& e : script_.events)
      if (e.command.kind == ScriptCommand::Colour && e.command.colour > gc::TeamColour::Red)
        throw std::invalid_argument(script_.source + ":" + std::to_string(e.line) +
                                    ": version 7 knows only the colours blue and red");
}

GameModel GameControllerSender::game() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return game_;
}

void GameControllerSender::run(const std::atomic<bool>& stop) {
  const std::uint16_t returnPort =
      options_.returnPort ? options_.returnPort : (options_.version == 7 ? 3838 : 3939);
  net::UdpSocket::Options so;
  so.bindAddress = options_.bindAddress;
  so.port = returnPort;
  so.fieldNetwork = options_.fieldNetwork;
  const std::uint32_t destination = net::parseIPv4(options_.address, "address");
  if (!options_.fieldNetwork && !net::isLoopback(destination))
    throw std::invalid_argument("address: " + options_.address +
                                " is not a loopback address (127.x.x.x); a field network needs "
                                "--field-network");
  net::UdpSocket socket(so);
  const rstime::Microseconds periodUs = static_cast<rstime::Microseconds>(1e6 / options_.rateHz);

  const rstime::Microseconds startUs = rstime::nowUs();
  rstime::Microseconds lastUs = startUs, nextSendUs = startUs;
  std::size_t nextEvent = 0;
  bool ended = false;
  auto say = [this](const std::string& line) {
    if (log_) log_(line);
  };

  while (!stop.load() && !(ended && options_.stopAtEnd)) {
    const rstime::Microseconds now = rstime::nowUs();
    const double t = static_cast<double>(now - startUs) / 1e6;
    bool changed = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      game_.advance(static_cast<double>(now - lastUs) / 1e6);
      lastUs = now;
      while (nextEvent < script_.events.size() && script_.events[nextEvent].atS <= t) {
        const ScriptEvent& e = script_.events[nextEvent++];
        apply(e.command, game_);
        changed = true;
        if (e.command.kind == ScriptCommand::End) ended = true;
        say(gcjson::dump({{"t", t}, {"line", e.line}, {"command", e.command.text}}));
      }
    }
    if (changed || now >= nextSendUs) {
      std::vector<std::uint8_t> bytes;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        bytes = game_.encode(options_.version);
      }
      if (socket.sendTo(bytes, destination, options_.port)) ++sent_;
      else say(gcjson::dump({{"t", t}, {"error", socket.error()}}));
      if (now >= nextSendUs) nextSendUs += periodUs;
      if (nextSendUs < now) nextSendUs = now + periodUs;
    }
    if (ended && options_.stopAtEnd) break;

    // Wait for a return packet until the next send or script event, at most 50 ms.
    rstime::Microseconds until = std::min(nextSendUs, rstime::nowUs() + 50'000);
    if (nextEvent < script_.events.size())
      until = std::min(until, startUs + static_cast<rstime::Microseconds>(
                                            script_.events[nextEvent].atS * 1e6));
    const rstime::Microseconds wait = std::max<rstime::Microseconds>(0, until - rstime::nowUs());
    if (auto d = socket.receive(wait)) {
      std::optional<std::string> description;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        description = game_.applyReturn(d->bytes, options_.version);
      }
      if (description) {
        ++returns_;
        say(gcjson::dump({{"t", static_cast<double>(rstime::nowUs() - startUs) / 1e6},
                          {"from", net::formatIPv4(d->fromAddress) + ":" + std::to_string(d->fromPort)},
                          {"return", gcjson::Json::parse(*description)}}));
        nextSendUs = rstime::nowUs();  // show the result at once
      }
    }
  }
}

}  // namespace gcsim
