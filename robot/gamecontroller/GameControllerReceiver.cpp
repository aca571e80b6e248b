#include "gamecontroller/GameControllerReceiver.hpp"

#include "transmitter/UdpSocket.hpp"
#include "utils/llog.hpp"
#include "utils/speech.hpp"

namespace gc {
namespace {
// The receive wait is cut into slices so a chest gesture is answered within 10 ms and tick()
// still ends within 100 ms.
constexpr rstime::Microseconds kSliceUs = 10'000;
constexpr rstime::Microseconds kTickUs = 100'000;
}  // namespace

GameControllerReceiver::GameControllerReceiver(const GameControllerConfig& config,
                                               Section<GameInfo>& out,
                                               const Section<ButtonPresses>* buttons,
                                               const Section<OwnState>* own, const rstime::Clock& clock)
    : config_(config), out_(out), buttons_(buttons), own_(own), clock_(clock), core_(config) {
  if (config_.connect) {
    net::UdpSocket::Options o;
    o.bindAddress = config_.bindAddress;
    o.port = config_.port;
    o.fieldNetwork = config_.fieldNetwork;
    socket_ = std::make_unique<net::UdpSocket>(o);
    llog(INFO) << "GameController v" << config_.version << " on " << config_.bindAddress << ":"
               << config_.port << ", team " << int{config_.teamNumber} << " player "
               << int{config_.playerNumber};
  } else {
    llog(INFO) << "gamecontroller.connect=false: playing the fallback game";
  }
  if (buttons_) lastGestures_ = buttons_->read().gestures;  // gestures from before are not ours
}

GameControllerReceiver::~GameControllerReceiver() = default;

std::uint16_t GameControllerReceiver::localPort() const {
  return socket_ ? socket_->localPort() : 0;
}

void GameControllerReceiver::tick() {
  const rstime::Microseconds end = rstime::nowUs() + kTickUs;
  for (rstime::Microseconds now = rstime::nowUs(); now < end; now = rstime::nowUs()) {
    const rstime::Microseconds wait = std::min(kSliceUs, end - now);
    if (socket_) {
      if (auto d = socket_->receive(wait)) {
        if (auto why = core_.onDatagram(d->bytes, d->fromAddress, clock_.nowUs()))
          llog(DEBUG1) << "dropped " << d->bytes.size() << " bytes from "
                       << net::formatIPv4(d->fromAddress) << ": " << name(*why);
      }
    } else {
      rstime::sleepForUs(wait);
    }
    pollButtons(clock_.nowUs());
  }
  const OwnState own = own_ ? own_->read() : OwnState{};
  if (auto o = core_.onTick(clock_.nowUs(), own_ ? &own : nullptr)) send(*o);
  report();
}

void GameControllerReceiver::pollButtons(rstime::Microseconds now) {
  if (!buttons_) return;
  const ButtonPresses b = buttons_->read();
  // Each gesture once, however slowly we poll (Motion counts them).
  if (b.gestures != lastGestures_ && b.chestClicks == config_.penaliseClicks) {
    if (auto o = core_.onChestClick(now)) send(*o);
  }
  lastGestures_ = b.gestures;
}

void GameControllerReceiver::send(const Outgoing& o) {
  if (!socket_) return;
  if (socket_->sendTo(o.bytes, o.address, o.port)) core_.noteReturnSent();
  else llog(WARNING) << "GameController return packet: " << socket_->error();
}

void GameControllerReceiver::report() {
  for (const Event& e : core_.takeEvents()) {
    switch (e.kind) {
      case Event::StateChanged:
        llog(INFO) << "game state: " << e.text;
        SAY(e.text);
        break;
      case Event::GameControllerHeard:
        llog(INFO) << "latched on to the GameController at " << e.text;
        break;
      case Event::GameControllerLost:
        llog(WARNING) << "GameController at " << e.text << " silent for "
                      << config_.timeoutUs / 1000 << " ms; keeping its last state";
        SAY("game controller lost");
        break;
      case Event::OtherGameController:
        llog(WARNING) << "ignoring a second GameController at " << e.text;
        break;
      case Event::ManualRequest:
        llog(INFO) << "chest button: asking the GameController to " << e.text
                   << " us; waiting for the GameController";
        break;
      case Event::ManualUnconfirmed:
        llog(WARNING) << "the GameController did not confirm the " << e.text << " request within "
                      << config_.manualHoldUs / 1000 << " ms";
        SAY("not confirmed");
        break;
      case Event::ButtonInterface:
        llog(INFO) << "chest button without a GameController: " << e.text;
        break;
      case Event::ButtonIgnored:
        llog(INFO) << "chest button ignored: " << e.text;
        SAY("the game controller decides");
        break;
    }
  }
  out_.write(core_.info());
}

}  // namespace gc
