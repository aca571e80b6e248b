// The Off-Nao remote control (§3.4.3, issue 18; README.md in this folder has the protocol): an
// ActionCommand body from the desktop that replaces behaviour's while remote control is on.
//  - The transmitter thread hands in each accepted `remote` command (drive()) or `release`.
//  - Perception's cycle (steer(), the PerceptionTap hook, just before behaviour's command goes
//    to Motion) puts the last command's body in place of behaviour's for its hold time after it
//    arrived, then STAND until the next one: a lost connection stops the robot within the hold
//    time. Behaviour's head and LEDs stay.
//  - A live GameController saying READY, SET or PLAYING turns it off (the robot plays by itself
//    then): Perception sees the game state in the same cycle, so no remote body reaches Motion
//    once a game is on, whatever the transmitter thread is doing.
// Never blocks Perception for longer than the copy of one body (the lock guards nothing else).
// Time is wall time (a person holds a key down), as the stream's rates (OffNaoTransmitter.hpp).
// Reads and writes no blackboard section itself; what it changes is the command Perception
// writes to `behaviour`.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>

#include "gamecontroller/GameInfo.hpp"
#include "recording/PerceptionTap.hpp"
#include "types/ActionCommand.hpp"
#include "utils/time.hpp"

namespace offnao {

class RemoteControl final : public recording::PerceptionTap {
 public:
  // Transmitter thread: drive with `body` for `holdUs` from now (turns remote control on).
  void drive(const ActionCommand::Body& body, rstime::Microseconds holdUs) {
    std::lock_guard<std::mutex> lock(mutex_);
    body_ = body;
    untilUs_ = rstime::nowUs() + holdUs;
    on_ = true;
    received_.fetch_add(1, std::memory_order_relaxed);
  }
  // Transmitter thread: behaviour's commands go to Motion again.
  void release() {
    std::lock_guard<std::mutex> lock(mutex_);
    on_ = false;
  }
  bool on() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return on_;
  }

  void perceptionTick(const recording::PerceptionTick&) override {}

  // Perception thread.
  void steer(ActionCommand::All& command, const gc::GameInfo& game) override {
    const bool gameOn = game.source == gc::Source::GameController &&
                        (game.state == gc::GameState::Ready || game.state == gc::GameState::Set ||
                         game.state == gc::GameState::Playing);
    ActionCommand::Body body;
    bool holding = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!on_) return;
      if (gameOn) {
        on_ = false;
        endedByGame_.fetch_add(1, std::memory_order_relaxed);
        return;
      }
      holding = rstime::nowUs() < untilUs_;
      body = body_;
    }
    if (holding) {
      command.body = body;
      steered_.fetch_add(1, std::memory_order_relaxed);
    } else {
      command.body = ActionCommand::Body{};
      command.body.actionType = ActionCommand::Body::STAND;
      lapsed_.fetch_add(1, std::memory_order_relaxed);
    }
  }

  // Counts for the exit summary and tests.
  std::uint64_t received() const { return received_.load(std::memory_order_relaxed); }  // commands
  std::uint64_t steered() const { return steered_.load(std::memory_order_relaxed); }    // cycles driven
  std::uint64_t lapsed() const { return lapsed_.load(std::memory_order_relaxed); }      // cycles stood: it lapsed
  std::uint64_t endedByGame() const { return endedByGame_.load(std::memory_order_relaxed); }

 private:
  mutable std::mutex mutex_;
  ActionCommand::Body body_{};
  rstime::Microseconds untilUs_ = 0;
  bool on_ = false;
  std::atomic<std::uint64_t> received_{0}, steered_{0}, lapsed_{0}, endedByGame_{0};
};

}  // namespace offnao
