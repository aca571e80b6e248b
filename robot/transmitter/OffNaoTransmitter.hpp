// The Off-Nao transmitter thread's module (§3.1.2, §3.4.3; issue 18): a TCP server (boost::asio,
// offnao.port, 10125 as in 2010) that streams what each client subscribes to (OffNaoProtocol.hpp)
// at the rate it asks for, and takes remote commands.
//  - Never blocks Perception or Motion: it reads blackboard snapshots, takes camera frames from
//    the frame slot (which Perception fills only when it can without waiting), and a client that
//    reads too slowly gets stream messages dropped (offnao.queuekb) and counted, not a stalled
//    thread. Its answers (hello, replies) are never dropped: a client waits for the answer to a
//    command, and Off-Nao's Auto Tune stalled for good on a camera command's lost reply (a TSan
//    run's slow client, its queue full of frames); one that leaves even those unread is closed.
//  - Not open to anyone: connections from outside offnao.allow and beyond offnao.maxclients are
//    closed at once; commands need offnao.secret (no secret configured: no commands) and are
//    refused while the GameController says the game is on (READY, SET or PLAYING from a live
//    GameController, §3.4.1); malformed input (truncated messages, huge lengths, unknown types
//    or commands) is refused. Every refusal is counted by reason (OffNaoStats).
//  - Rates are wall time (a person watches the stream), like a socket wait's bound (Clock.hpp).
// Reads: motion, perception, localisation, behaviour, game; the frame slot. Writes: no blackboard
// section; the "record" command starts and stops the Recorder, "remote" drives the RemoteControl
// (which Perception applies to behaviour's command), "camera" sets a control on the Camera,
// "calibration" hands camera offsets to Perception's kinematics (and saves them).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "blackboard/Blackboard.hpp"
#include "perception/kinematics/CameraCalibration.hpp"
#include "perception/vision/camera/Camera.hpp"
#include "recording/Recorder.hpp"
#include "thread/Module.hpp"
#include "transmitter/OffNaoConfig.hpp"
#include "transmitter/OffNaoFrameSlot.hpp"
#include "transmitter/OffNaoProtocol.hpp"
#include "transmitter/RemoteControl.hpp"
#include "utils/time.hpp"

namespace offnao {

// Shared with main (the exit summary) and tests; outlives rebuilt modules.
struct OffNaoStats {
  std::atomic<std::uint64_t> connections{0};  // accepted
  std::atomic<std::uint64_t> clients{0};      // connected now
  std::atomic<std::uint64_t> messagesIn{0}, messagesOut{0}, bytesOut{0};
  std::atomic<std::uint64_t> dropped{0};      // messages not queued: the client was too slow
  std::atomic<std::uint64_t> commands{0};     // carried out
  std::array<std::atomic<std::uint64_t>, kRejectionCount> refused{};
  std::uint64_t refusedCount(Rejection r) const { return refused[static_cast<std::size_t>(r)].load(); }
  std::uint64_t refusedTotal() const {
    std::uint64_t n = 0;
    for (const auto& r : refused) n += r.load();
    return n;
  }
};

class OffNaoTransmitter : public Module {
 public:
  // Listens on offnao.address:port; a port another process holds is said once (WARNING) and
  // tried again every 5 s, the thread idling meanwhile (port() is then 0).
  // `recorder`, `remote` and `camera` may be null (that command is then unsupported, and says so).
  OffNaoTransmitter(const OffNaoConfig& config, const Blackboard& bb, std::shared_ptr<OffNaoFrameSlot> frames,
                    std::shared_ptr<recording::Recorder> recorder, std::shared_ptr<OffNaoStats> stats,
                    std::string robotName, std::shared_ptr<RemoteControl> remote = nullptr,
                    std::shared_ptr<vision::Camera> camera = nullptr,
                    std::shared_ptr<kinematics::CameraCalibration> calibration = nullptr);
  ~OffNaoTransmitter() override;
  // Serves the sockets for up to ~50 ms, then streams what is due.
  void tick() override;
  std::uint16_t port() const;  // the bound port (offnao.port=0: the one the system chose)

  struct Client;

 private:
  bool listen();
  void accept();
  void read(const std::shared_ptr<Client>& c);
  void handle(const std::shared_ptr<Client>& c, const std::vector<std::uint8_t>& payload);
  void reply(const std::shared_ptr<Client>& c, const std::string& to, bool ok, const std::string& reason);
  // Stream: dropped when the client's queue is full. Answer: queued past the cap (a client that
  // lets 64 KiB of answers pile up behind a full queue is closed).
  enum class Delivery { Stream, Answer };
  void send(const std::shared_ptr<Client>& c, std::shared_ptr<const std::vector<std::uint8_t>> message,
            Delivery delivery = Delivery::Stream);
  void write(const std::shared_ptr<Client>& c);
  void close(const std::shared_ptr<Client>& c);
  void refuse(Rejection r) { stats_->refused[static_cast<std::size_t>(r)].fetch_add(1); }
  void stream();

  struct Io;
  OffNaoConfig config_;
  const Blackboard& bb_;
  std::shared_ptr<OffNaoFrameSlot> frames_;
  std::shared_ptr<recording::Recorder> recorder_;
  std::shared_ptr<RemoteControl> remote_;
  std::shared_ptr<vision::Camera> camera_;
  std::shared_ptr<kinematics::CameraCalibration> calibration_;
  std::shared_ptr<OffNaoStats> stats_;
  std::string robot_;
  std::unique_ptr<Io> io_;
  std::vector<std::shared_ptr<Client>> clients_;
  bool listening_ = false, warned_ = false;
  rstime::Microseconds retryUs_ = 0;
};

}  // namespace offnao
