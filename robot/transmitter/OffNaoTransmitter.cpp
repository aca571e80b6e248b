#include "transmitter/OffNaoTransmitter.hpp"

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>

#include "recording/RecordingFile.hpp"
#include "recording/RecordingFormat.hpp"
#include "transmitter/UdpSocket.hpp"
#include "utils/llog.hpp"
#include "utils/time.hpp"

namespace asio = boost::asio;
using asio::ip::tcp;

namespace offnao {

using json = nlohmann::json;
using Message_ = std::shared_ptr<const std::vector<std::uint8_t>>;

struct OffNaoTransmitter::Io {
  asio::io_context context;
  tcp::acceptor acceptor{context};
};

struct OffNaoTransmitter::Client {
  explicit Client(asio::io_context& io) : socket(io) {}
  tcp::socket socket;
  std::string peer;
  MessageSplitter splitter;
  std::array<std::uint8_t, 4096> readBuffer{};
  struct Queued {
    Message_ message;
    bool answer;
  };
  std::deque<Queued> queue;
  std::size_t queuedBytes = 0, answerBytes = 0;  // all of the queue; its answers
  bool writing = false, closed = false;
  Subscribe subscription;
  rstime::Microseconds nextUs = 0;
};

namespace {
Message_ message(const json& j) { return std::make_shared<const std::vector<std::uint8_t>>(frame(j)); }
}  // namespace

OffNaoTransmitter::OffNaoTransmitter(const OffNaoConfig& config, const Blackboard& bb,
                                     std::shared_ptr<OffNaoFrameSlot> frames,
                                     std::shared_ptr<recording::Recorder> recorder,
                                     std::shared_ptr<OffNaoStats> stats, std::string robotName,
                                     std::shared_ptr<RemoteControl> remote, std::shared_ptr<vision::Camera> camera,
                                     std::shared_ptr<kinematics::CameraCalibration> calibration)
    : config_(config),
      bb_(bb),
      frames_(std::move(frames)),
      recorder_(std::move(recorder)),
      remote_(std::move(remote)),
      camera_(std::move(camera)),
      calibration_(std::move(calibration)),
      stats_(stats ? std::move(stats) : std::make_shared<OffNaoStats>()),
      robot_(std::move(robotName)),
      io_(std::make_unique<Io>()) {
  stats_->clients = 0;
  listen();
}

bool OffNaoTransmitter::listen() {
  const tcp::endpoint at(asio::ip::address_v4(net::parseIPv4(config_.address, "offnao.address")), config_.port);
  boost::system::error_code ec;
  io_->acceptor.open(at.protocol(), ec);
  if (!ec) io_->acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
  if (!ec) io_->acceptor.bind(at, ec);
  if (!ec) io_->acceptor.listen(16, ec);
  if (ec) {
    // Several runswifts on one workstation (a simulated match) share the port: the first has the
    // stream, the others say so once and try again now and then, without restarting the thread.
    boost::system::error_code ignored;
    io_->acceptor.close(ignored);
    if (!warned_)
      llog(WARNING) << "Off-Nao transmitter cannot listen on " << config_.address << ":" << config_.port << ": "
                    << ec.message() << " (trying again every 5 s)";
    warned_ = true;
    retryUs_ = rstime::nowUs() + 5'000'000;
    return false;
  }
  listening_ = true;
  llog(INFO) << "Off-Nao transmitter listening on " << config_.address << ":" << port();
  accept();
  return true;
}

OffNaoTransmitter::~OffNaoTransmitter() {
  boost::system::error_code ec;
  for (const auto& c : clients_) c->socket.close(ec);
  io_->acceptor.close(ec);
  stats_->clients = 0;
}

std::uint16_t OffNaoTransmitter::port() const {
  boost::system::error_code ec;
  return listening_ ? io_->acceptor.local_endpoint(ec).port() : 0;
}

void OffNaoTransmitter::accept() {
  auto c = std::make_shared<Client>(io_->context);
  io_->acceptor.async_accept(c->socket, [this, c](const boost::system::error_code& ec) {
    if (ec == asio::error::operation_aborted) return;
    if (!ec) {
      boost::system::error_code e2;
      const tcp::endpoint peer = c->socket.remote_endpoint(e2);
      const std::uint32_t a = e2 ? 0 : (peer.address().is_v4() ? peer.address().to_v4().to_uint() : 0);
      c->peer = e2 ? "?" : peer.address().to_string() + ":" + std::to_string(peer.port());
      bool allowed = false;
      for (const Network& n : config_.allow) allowed = allowed || (a != 0 && n.contains(a));
      if (!allowed) {
        refuse(Rejection::NotAllowed);
        llog(WARNING) << "Off-Nao: connection from " << c->peer << " refused: not in offnao.allow";
        c->socket.close(e2);
      } else if (clients_.size() >= static_cast<std::size_t>(config_.maxClients)) {
        refuse(Rejection::TooManyClients);
        llog(WARNING) << "Off-Nao: connection from " << c->peer << " refused: offnao.maxclients=" << config_.maxClients
                      << " already connected";
        c->socket.close(e2);
      } else {
        c->socket.set_option(tcp::no_delay(true), e2);
        clients_.push_back(c);
        stats_->connections.fetch_add(1);
        stats_->clients = clients_.size();
        llog(INFO) << "Off-Nao: client " << c->peer << " connected";
        json parts = json::array();
        for (Part p : {kFrames, kSensors, kPerception}) parts.push_back(partName(p));
        send(c, message({{"type", "hello"}, {"major", recording::kMajorVersion}, {"minor", recording::kMinorVersion},
                         {"robot", robot_}, {"parts", parts}}),
             Delivery::Answer);
        read(c);
      }
    }
    accept();
  });
}

void OffNaoTransmitter::read(const std::shared_ptr<Client>& c) {
  c->socket.async_read_some(asio::buffer(c->readBuffer), [this, c](const boost::system::error_code& ec, std::size_t n) {
    if (c->closed) return;
    if (ec) {
      close(c);
      return;
    }
    c->splitter.feed(c->readBuffer.data(), n);
    std::vector<std::uint8_t> payload;
    while (!c->closed && c->splitter.next(payload)) handle(c, payload);
    if (c->splitter.broken()) {
      refuse(Rejection::TooLong);
      llog(WARNING) << "Off-Nao: client " << c->peer << " sent a message of " << c->splitter.badLength()
                    << " bytes (at most " << kMaxClientMessage << "): connection closed";
      close(c);
      return;
    }
    if (!c->closed) read(c);
  });
}

void OffNaoTransmitter::reply(const std::shared_ptr<Client>& c, const std::string& to, bool ok, const std::string& reason) {
  send(c, message({{"type", "reply"}, {"to", to}, {"ok", ok}, {"reason", reason}}), Delivery::Answer);
}

void OffNaoTransmitter::handle(const std::shared_ptr<Client>& c, const std::vector<std::uint8_t>& payload) {
  stats_->messagesIn.fetch_add(1);
  const Parsed p = parseClientMessage(payload.data(), payload.size());
  if (!p.ok) {
    refuse(p.rejection);
    llog(INFO) << "Off-Nao: client " << c->peer << ": message refused: " << name(p.rejection) << " (" << p.detail << ")";
    reply(c, "?", false, std::string(name(p.rejection)) + ": " + p.detail);
    return;
  }
  if (std::holds_alternative<Ping>(p.message)) {
    reply(c, "ping", true, "");
  } else if (const auto* s = std::get_if<Subscribe>(&p.message)) {
    c->subscription = *s;
    c->nextUs = 0;
    reply(c, "subscribe", true, "");
  } else if (const auto* cmd = std::get_if<Command>(&p.message)) {
    const auto no = [&](Rejection r, const std::string& why) {
      refuse(r);
      llog(WARNING) << "Off-Nao: client " << c->peer << ": command '" << cmd->command.substr(0, 32)
                    << "' refused: " << why;
      reply(c, "command", false, std::string(name(r)) + ": " + why);
    };
    if (config_.secret.empty()) return no(Rejection::BadSecret, "no offnao.secret is configured: commands are off");
    if (!secretEquals(cmd->secret, config_.secret)) return no(Rejection::BadSecret, "wrong secret");
    const gc::GameInfo g = bb_.game.read();
    if (g.source == gc::Source::GameController &&
        (g.state == gc::GameState::Ready || g.state == gc::GameState::Set || g.state == gc::GameState::Playing))
      return no(Rejection::GameOn, std::string("the GameController says ") + std::string(gc::name(g.state)));
    if (cmd->command == "record") {
      const auto action = cmd->args.find("action");
      if (action == cmd->args.end() || !action->is_string()) return no(Rejection::BadField, "record needs action start or stop");
      if (!recorder_) return no(Rejection::Unsupported, "no recorder in this runswift");
      const std::string a = action->get<std::string>();
      try {
        if (a == "start")
          recorder_->start();  // record.path: a client never names a file on the robot
        else if (a == "stop")
          recorder_->stop();
        else
          return no(Rejection::BadField, "record action '" + a.substr(0, 16) + "' is not start or stop");
      } catch (const std::exception& e) {
        return no(Rejection::CommandFailed, e.what());
      }
      stats_->commands.fetch_add(1);
      llog(INFO) << "Off-Nao: client " << c->peer << ": record " << a;
      reply(c, "command", true, "record " + a);
    } else if (cmd->command == "remote") {
      std::string why;
      const std::optional<RemoteArgs> r = parseRemoteArgs(cmd->args, &why);
      if (!r) return no(Rejection::BadField, why);
      if (!remote_) return no(Rejection::Unsupported, "no remote control in this runswift (no Perception thread)");
      std::string what;
      if (r->release) {
        remote_->release();
        what = "remote release";
      } else {
        remote_->drive(r->body, r->holdMs * 1000);
        char text[160];
        std::snprintf(text, sizeof text, "remote %s forward %d left %d turn %.2f%s for %lld ms",
                      r->body.actionType == ActionCommand::Body::WALK    ? "walk"
                      : r->body.actionType == ActionCommand::Body::KICK ? "kick"
                                                                         : "stand",
                      r->body.forward, r->body.left, static_cast<double>(r->body.turn),
                      r->body.actionType == ActionCommand::Body::KICK
                          ? (" power " + std::to_string(r->body.power).substr(0, 4)).c_str()
                          : "",
                      static_cast<long long>(r->holdMs));
        what = text;
      }
      stats_->commands.fetch_add(1);
      llog(INFO) << "Off-Nao: client " << c->peer << ": " << what;
      reply(c, "command", true, what);
    } else if (cmd->command == "camera") {
      std::string why;
      const std::optional<CameraArgs> a = parseCameraArgs(cmd->args, &why);
      if (!a) return no(Rejection::BadField, why);
      if (!camera_) return no(Rejection::Unsupported, "there is no camera (vision.camera=none, or no Perception thread)");
      const std::string refused =
          camera_->setControl(a->bottom ? kinematics::Camera::Bottom : kinematics::Camera::Top, a->id, a->value);
      const std::string what =
          std::string("camera ") + (a->bottom ? "bottom " : "top ") + a->name + "=" + std::to_string(a->value);
      if (!refused.empty())
        return no(camera_->hasControls() ? Rejection::CommandFailed : Rejection::Unsupported, what + ": " + refused);
      stats_->commands.fetch_add(1);
      llog(INFO) << "Off-Nao: client " << c->peer << ": " << what;
      reply(c, "command", true, what);
    } else if (cmd->command == "calibration") {  // §4.7: camera offsets from the Kinematic calibration tab
      std::string why;
      const std::optional<CalibrationArgs> a = parseCalibrationArgs(cmd->args, &why);
      if (!a) return no(Rejection::BadField, why);
      if (!calibration_) return no(Rejection::Unsupported, "no Perception thread to apply camera offsets to");
      kinematics::CameraOffsetsDeg o = calibration_->current();
      float* fields[] = {&o.xTop, &o.yTop, &o.xBottom, &o.yBottom};
      for (std::size_t i = 0; i < a->offsetDeg.size(); ++i)
        if (a->offsetDeg[i]) *fields[i] = a->relative ? *fields[i] + *a->offsetDeg[i] : *a->offsetDeg[i];
      for (const float* f : fields)
        if (std::fabs(*f) > kCalibrationMaxDeg)
          return no(Rejection::BadField, "the offsets would be beyond +-45 degrees: " + std::to_string(*f));
      const bool save = a->save && !calibration_->file().empty();
      const std::string failed = calibration_->set(o, save);
      if (!failed.empty()) return no(Rejection::CommandFailed, "offsets not applied: " + failed);
      char text[200];
      std::snprintf(text, sizeof text, "calibration top yaw %.2f pitch %.2f, bottom yaw %.2f pitch %.2f deg, applied",
                    static_cast<double>(o.xTop), static_cast<double>(o.yTop), static_cast<double>(o.xBottom),
                    static_cast<double>(o.yBottom));
      const std::string what = std::string(text) + (save ? ", saved to " + calibration_->file() : ", not saved");
      stats_->commands.fetch_add(1);
      llog(INFO) << "Off-Nao: client " << c->peer << ": " << what;
      reply(c, "command", true, what);
    } else {
      return no(Rejection::UnknownCommand, "'" + cmd->command.substr(0, 32) + "'");
    }
  }
}

void OffNaoTransmitter::send(const std::shared_ptr<Client>& c, Message_ m, Delivery delivery) {
  if (c->closed) return;
  // One message always fits (a frame is larger than a small queue); behind it, the cap holds for
  // the stream. An answer is a few hundred bytes and is waited for: it goes past the cap, up to
  // kAnswerSlackBytes of answers waiting, which no client that reads at all reaches (hundreds of
  // unanswered commands).
  constexpr std::size_t kAnswerSlackBytes = 64 * 1024;
  const std::size_t cap = static_cast<std::size_t>(config_.queueKb) * 1024;
  if (!c->queue.empty() && c->queuedBytes + m->size() > cap) {
    if (delivery == Delivery::Stream) {
      stats_->dropped.fetch_add(1);  // a slow client loses stream messages; nobody waits for it
      return;
    }
    if (c->answerBytes + m->size() > kAnswerSlackBytes) {
      llog(WARNING) << "Off-Nao: client " << c->peer << " reads not even its answers ("
                    << c->answerBytes / 1024 << " KiB of them waiting): closed";
      close(c);
      return;
    }
  }
  const bool answer = delivery == Delivery::Answer;
  c->queuedBytes += m->size();
  if (answer) c->answerBytes += m->size();
  c->queue.push_back({std::move(m), answer});
  if (!c->writing) write(c);
}

void OffNaoTransmitter::write(const std::shared_ptr<Client>& c) {
  if (c->queue.empty() || c->closed) {
    c->writing = false;
    return;
  }
  c->writing = true;
  const Message_ m = c->queue.front().message;
  asio::async_write(c->socket, asio::buffer(*m), [this, c, m](const boost::system::error_code& ec, std::size_t n) {
    if (c->closed) return;
    if (ec) {
      close(c);
      return;
    }
    if (c->queue.front().answer) c->answerBytes -= m->size();
    c->queue.pop_front();
    c->queuedBytes -= m->size();
    stats_->messagesOut.fetch_add(1);
    stats_->bytesOut.fetch_add(n);
    write(c);
  });
}

void OffNaoTransmitter::close(const std::shared_ptr<Client>& c) {
  if (c->closed) return;
  c->closed = true;
  boost::system::error_code ec;
  c->socket.close(ec);
  std::erase(clients_, c);
  stats_->clients = clients_.size();
  llog(INFO) << "Off-Nao: client " << c->peer << " disconnected";
}

void OffNaoTransmitter::stream() {
  const rstime::Microseconds now = rstime::nowUs();
  Message_ perception, sensors, frame;
  std::optional<recording::CameraRecord> fresh;
  bool frameTaken = false;
  const std::vector<std::shared_ptr<Client>> clients = clients_;  // send() may close one
  for (const auto& c : clients) {
    const Subscribe& s = c->subscription;
    if (s.rateHz <= 0 || s.parts == 0 || now < c->nextUs) continue;
    // The next one a period after this one was due, not after now: ticks of ~20 ms would otherwise
    // turn 30 a second into 20. A client that fell behind (a stall) starts afresh, no burst.
    const auto periodUs = static_cast<rstime::Microseconds>(1e6 / s.rateHz);
    c->nextUs = c->nextUs == 0 || c->nextUs + periodUs < now ? now + periodUs : c->nextUs + periodUs;
    if (s.parts & kPerception) {
      if (!perception) {
        const MotionBlackboard m = bb_.motion.read();
        const PerceptionBlackboard p = bb_.perception.read();
        const recording::PerceptionRecord r = recording::perceptionRecord(
            m.sensorTimestamp, m, p, true, p.vision.timestampUs, bb_.localisation.read(), bb_.behaviour.read().request,
            bb_.game.read(), bb_.team.read(), m.sensorTimestamp);  // the stream's "now": Motion's newest stamp
        perception = message(recording::encode(r));
      }
      send(c, perception);
    }
    if (s.parts & kSensors) {
      if (!sensors) {
        const MotionBlackboard m = bb_.motion.read();
        TouchFrame f;
        f.sensors = m.sensors;
        f.timestamp = m.sensorTimestamp;
        f.sequence = m.ticks;
        sensors = message(recording::encode(f));
      }
      send(c, sensors);
    }
    if ((s.parts & kFrames) && frames_) {
      if (!frameTaken) {
        frameTaken = true;
        fresh = frames_->take();
        if (fresh) {
          vision::CameraFrame f;
          f.yuyv = fresh->yuyv.data();
          f.width = fresh->width;
          f.height = fresh->height;
          f.timestampUs = fresh->timestampUs;
          f.which = fresh->which;
          frame = message(recording::encode(f));
        }
        frames_->want();  // Perception's next frame, for the next time a client is due
      }
      if (frame) send(c, frame);
    }
  }
}

void OffNaoTransmitter::tick() {
  if (!listening_) {
    if (rstime::nowUs() < retryUs_ || !listen()) {
      rstime::sleepForUs(100'000);
      return;
    }
  }
  io_->context.restart();
  io_->context.run_for(std::chrono::milliseconds(20));
  stream();
  io_->context.poll();
}

}  // namespace offnao
