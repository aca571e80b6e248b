#include "gamecontroller/GameControllerCore.hpp"

#include <algorithm>

#include "gamecontroller/GameControlV18.hpp"
#include "gamecontroller/GameControlV7.hpp"
#include "gamecontroller/GameInterpreter.hpp"
#include "transmitter/UdpSocket.hpp"

namespace gc {
namespace {
constexpr std::size_t kMaxWarnedAddresses = 8;  // a hostile network must not grow this
constexpr std::uint16_t kPenaltyManual = 15;     // PENALTY_MANUAL in both versions

std::string dotted(std::uint32_t a) {
  return std::to_string(a >> 24) + "." + std::to_string((a >> 16) & 0xFF) + "." +
         std::to_string((a >> 8) & 0xFF) + "." + std::to_string(a & 0xFF);
}
}  // namespace

GameControllerCore::GameControllerCore(const GameControllerConfig& config)
    : config_(config), local_(fallbackGameInfo(config)), info_(local_) {
  validate(config_);
}

void GameControllerCore::emit(Event::Kind k, std::string text) {
  events_.push_back(Event{k, std::move(text)});
}

std::vector<Event> GameControllerCore::takeEvents() {
  std::vector<Event> out;
  out.swap(events_);
  return out;
}

std::optional<Rejection> GameControllerCore::onDatagram(std::span<const std::uint8_t> bytes,
                                                        std::uint32_t fromAddress,
                                                        rstime::Microseconds now) {
  ParsedGame parsed = parseGamePacket(config_.version, bytes, config_.teamNumber,
                                      config_.playerNumber);
  std::optional<Rejection> rejection;
  if (!config_.fieldNetwork && !net::isLoopback(fromAddress)) {
    // A workstation (simulator, tests, a run by hand) answers no GameController but its own
    // host's: a referee on the LAN must not steer it, and its return packets could not go back.
    rejection = Rejection::OffHost;
  } else if ((fromAddress & config_.acceptMask) != config_.acceptAddress) {
    rejection = Rejection::NotAccepted;
  } else if (!parsed) {
    rejection = parsed.rejection();
  } else if (latched_ && *latched_ != fromAddress) {
    // §3.4.1 hostile networks: a second GameController (another field's, a team's test
    // laptop) must not steer our robots; the first one keeps control until it falls silent.
    rejection = Rejection::OtherGameController;
    if (warnedAddresses_.size() < kMaxWarnedAddresses &&
        std::find(warnedAddresses_.begin(), warnedAddresses_.end(), fromAddress) ==
            warnedAddresses_.end()) {
      warnedAddresses_.push_back(fromAddress);
      emit(Event::OtherGameController, dotted(fromAddress));
    }
  }
  if (rejection) {
    ++dropped_[static_cast<std::size_t>(*rejection)];
    recompute(now);
    return rejection;
  }
  if (!latched_) {
    latched_ = fromAddress;
    emit(Event::GameControllerHeard, dotted(fromAddress));
    nextReturnUs_ = now;  // report ourselves at once
  }
  ++accepted_;
  lastPacketUs_ = now;
  gc_ = *parsed;
  if (config_.version == static_cast<int>(v7::kVersion) && gc_->ourGoalColour == GoalColour::None)
    gc_->ourGoalColour = configuredGoalColour(config_, gc_->ourColour, gc_->firstHalf);
  recompute(now);
  return std::nullopt;
}

std::optional<Outgoing> GameControllerCore::onChestClick(rstime::Microseconds now) {
  std::optional<Outgoing> out;
  if (live() && config_.version == static_cast<int>(v7::kVersion)) {
    // A second press while a request waits asks for the opposite (the referee changed mind).
    const bool penalise = pending_ ? !pending_->penalise : !info_.penalised;
    pending_ = Pending{penalise, now + config_.manualHoldUs};
    out = v7Return(penalise ? v7::kManualPenalise : v7::kManualUnpenalise);
    emit(Event::ManualRequest, penalise ? "penalise" : "unpenalise");
  } else if (live()) {
    emit(Event::ButtonIgnored, "the GameController decides penalties");
  } else {
    // The SPL button interface for games without a GameController.
    if (local_.penalised) {
      local_.penalised = false;
      local_.penalty = 0;
      local_.state = GameState::Playing;
      emit(Event::ButtonInterface, "unpenalised");
    } else {
      local_.penalised = true;
      local_.penalty = kPenaltyManual;
      emit(Event::ButtonInterface, "penalised");
    }
    local_.secsTillUnpenalised = 0;
  }
  recompute(now);
  return out;
}

std::optional<Outgoing> GameControllerCore::onTick(rstime::Microseconds now, const OwnState* own) {
  if (latched_ && now - lastPacketUs_ > config_.timeoutUs) {
    emit(Event::GameControllerLost, dotted(*latched_));
    local_ = *gc_;
    local_.source = Source::GameControllerLost;
    gc_.reset();
    latched_.reset();
    warnedAddresses_.clear();
  }
  recompute(now);

  if (!live() || config_.statusRateHz <= 0 || now < nextReturnUs_) return std::nullopt;
  nextReturnUs_ = now + static_cast<rstime::Microseconds>(1e6 / config_.statusRateHz);
  if (config_.version == static_cast<int>(v7::kVersion)) {
    // A waiting request is repeated (a lost datagram must not lose the referee's press; the
    // GameController ignores a repeated message), otherwise ALIVE.
    if (pending_) return v7Return(pending_->penalise ? v7::kManualPenalise : v7::kManualUnpenalise);
    return v7Return(v7::kAlive);
  }
  v18::ReturnData r;
  r.playerNum = config_.playerNumber;
  r.teamNum = config_.teamNumber;
  if (own) {
    r.fallen = own->fallen ? 1 : 0;
    r.pose = {own->pose.x, own->pose.y, own->pose.theta};
    r.ballAge = own->ballSeenUs > 0 ? static_cast<float>(now - own->ballSeenUs) / 1e6f : -1.0f;
    r.ball = {own->ballRr.x(), own->ballRr.y()};
  }
  return Outgoing{v18::encodeReturn(r), *latched_, config_.effectiveReturnPort()};
}

Outgoing GameControllerCore::v7Return(std::uint32_t message) const {
  v7::ReturnData r;
  r.team = config_.teamNumber;
  r.player = config_.playerNumber;
  r.message = message;
  return Outgoing{v7::encodeReturn(r), latched_.value_or(0), config_.effectiveReturnPort()};
}

void GameControllerCore::noteReturnSent() {
  ++returnsSent_;
  info_.returnsSent = returnsSent_;
}

void GameControllerCore::recompute(rstime::Microseconds now) {
  GameInfo e = gc_ ? *gc_ : local_;
  if (pending_) {
    if (gc_ && gc_->penalised == pending_->penalise) {
      pending_.reset();  // confirmed: the change of penalised below says so
    } else if (now >= pending_->untilUs || !gc_) {
      emit(Event::ManualUnconfirmed, pending_->penalise ? "penalise" : "unpenalise");
      pending_.reset();  // not confirmed in time: the GameController rules
    } else {
      e.manualRequestPending = true;
      e.manualRequestPenalise = pending_->penalise;
    }
  }
  e.gameControllerAddress = latched_.value_or(0);
  e.lastPacketUs = lastPacketUs_;
  e.accepted = accepted_;
  e.dropped = dropped_;
  e.returnsSent = returnsSent_;

  // §3.4.1/§3.2.3: the robot says every change of what it will do, so a referee's call can be
  // checked without a laptop.
  if (e.penalised && !info_.penalised) {
    emit(Event::StateChanged, "penalised");
  } else if (!e.penalised && (info_.penalised || e.state != info_.state)) {
    emit(Event::StateChanged, std::string(spokenName(e.state)));
  }
  info_ = e;
}

}  // namespace gc
