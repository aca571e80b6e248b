// The Off-Nao commands through the real runswift (issue 18): a loopback client starts a
// recording (a ring of files), drives the robot by remote control as a key held down would
// (a walk held for 1 s, sent every 200 ms for ~1 s), asks for a camera control runswift has no camera for, and
// goes away. The recording then holds what Perception handed to Motion: behaviour's commands
// replaced by the walk while it was driven, STAND once the last command lapsed (a lost
// connection stops the robot), and each ring file reads on its own.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <csignal>
#include <fstream>
#include <memory>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "../support/ChildProcess.hpp"
#include "../support/OffNaoClient.hpp"
#include "recording/RecordingFile.hpp"
#include "transmitter/OffNaoProtocol.hpp"
#include "../support/TextFile.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

using testsupport::freeTcpPort;

// The shared loopback client, connecting as soon as runswift listens (its start-up, up to 10 s),
// with the commands this test sends.
class Client : public testsupport::OffNaoClient {
 public:
  explicit Client(std::uint16_t port) : OffNaoClient(port, 200, 5) {}
  json command(const std::string& command, const json& args) {
    if (!send(json{{"type", "command"}, {"secret", "e2e"}, {"command", command}, {"args", args}})) return nullptr;
    // The reply, past the stream's records: a client subscribed to perception gets them between
    // (the camera-offsets test once read a perception record as the calibration command's answer).
    return receiveType("reply");
  }
};

}  // namespace

TEST(OffNaoRunswift, RemoteControlReachesWhatPerceptionHandsToMotionAndStopsWhenTheClientGoes) {
  const fs::path dir = fs::temp_directory_path() / ("rs-offnao-e2e-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "config");
  const std::uint16_t port = freeTcpPort();
  testsupport::ChildProcess rs(
      {RUNSWIFT_PATH, "--config-dir", (dir / "config").string(), "--robot", "testbot", "--touch", "Null", "--effector",
       "Null", "--camera", "none", "--debug.logpath", (dir / "log").string(), "--speech.output", "log",
       "--debug.gamecontroller", "false", "--debug.naotransmitter", "false", "--debug.naoreceiver", "false",
       "--debug.shutdowntime", "5", "--offnao.port", std::to_string(port), "--offnao.secret", "e2e", "--record.path",
       (dir / "run.rsrec").string(), "--record.files", "2", "--record.maxmb", "1"},
      dir / "runswift.out");
  ASSERT_TRUE(rs.started());
  {
    Client c(port);
    ASSERT_TRUE(c.connected()) << "no Off-Nao transmitter on port " << port;
    ASSERT_EQ(c.receive().value("type", ""), "hello");
    json r = c.command("record", {{"action", "start"}});
    ASSERT_TRUE(r.value("ok", false)) << r.dump();
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(1000);
    int driven = 0;
    while (std::chrono::steady_clock::now() < until) {  // a key held down
      r = c.command("remote", {{"body", "walk"}, {"forward", 120}, {"turn", -0.3}, {"timeoutMs", 1000}});
      ASSERT_TRUE(r.value("ok", false)) << r.dump();
      ++driven;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    EXPECT_GE(driven, 4);
    r = c.command("camera", {{"control", "exposure"}, {"value", 40}});
    EXPECT_FALSE(r.value("ok", true));
    EXPECT_NE(r.value("reason", "").find("there is no camera"), std::string::npos) << r.dump();
  }  // gone, with the robot walking
  ASSERT_EQ(rs.wait(30'000), 0) << rs.output();
  const std::string out = rs.output();
  EXPECT_NE(out.find("remote control: "), std::string::npos) << out;

  // The ring: record.path's file from the start (-0001), then the command's (-0002); two kept.
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".rsrec") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_EQ(files.size(), 2u) << out;
  EXPECT_EQ(files[0].filename(), "run-0001.rsrec");
  EXPECT_EQ(files[1].filename(), "run-0002.rsrec");
  // In the command's file: behaviour's commands (not a walk), then the walk, then STAND.
  recording::RecordingReader reader(files[1].string());
  EXPECT_EQ(reader.header()["ring"]["index"], 2);
  std::vector<std::pair<int, int>> runs;  // (action type, cycles in a row)
  while (auto rec = reader.next()) {
    if (rec->type != "perception") continue;
    const json& body = rec->body["action"]["body"];
    const int type = body.value("actionType", -1);
    if (type == ActionCommand::Body::WALK) {
      EXPECT_EQ(body.value("forward", 0), 120);
      EXPECT_NEAR(body.value("turn", 0.0), -0.3, 1e-6);
    }
    if (runs.empty() || runs.back().first != type)
      runs.push_back({type, 1});
    else
      ++runs.back().second;
  }
  std::string seen;
  for (const auto& [type, n] : runs) seen += std::to_string(type) + "x" + std::to_string(n) + " ";
  ASSERT_GE(runs.size(), 2u) << seen;
  std::size_t walk = 0;
  while (walk < runs.size() && runs[walk].first != ActionCommand::Body::WALK) ++walk;
  ASSERT_LT(walk, runs.size()) << "no walk in the recording: " << seen;
  EXPECT_GE(runs[walk].second, 15) << "~1 s of the walk at 30 Hz: " << seen;  // driven without a gap
  ASSERT_EQ(walk + 2, runs.size()) << "the walk, then STAND to the end: " << seen;
  EXPECT_EQ(runs.back().first, ActionCommand::Body::STAND) << seen;
  EXPECT_GE(runs.back().second, 30) << seen;
  fs::remove_all(dir);
}

namespace {

// The top camera's camera-to-robot rotation in the next perception record the stream sends
// after Perception's first cycles.
std::array<float, 9> topCameraRotation(Client& c) {
  for (int i = 0; i < 50; ++i) {
    const json p = c.receiveType("perception");
    if (p.is_null()) break;
    // Streamed before Perception's first cycles: the section's initial geometry, not the stage's.
    if (p.value("cycle", 0) < 2) continue;
    const json& t = p["kinematics"]["topCamera"];
    if (!t.is_array() || t.size() != 12) continue;
    std::array<float, 9> r{};
    for (std::size_t k = 0; k < 9; ++k) r[k] = t[k].get<float>();
    return r;
  }
  ADD_FAILURE() << "no perception record with the top camera's pose";
  return {};
}

// The angle (degrees) of the rotation between two row-major rotation matrices: acos((tr(A^T B) - 1) / 2).
double degreesBetween(const std::array<float, 9>& a, const std::array<float, 9>& b) {
  double trace = 0;
  for (std::size_t i = 0; i < 9; ++i) trace += static_cast<double>(a[i]) * static_cast<double>(b[i]);
  return std::acos(std::clamp((trace - 1) / 2, -1.0, 1.0)) * 180 / 3.14159265358979323846;
}

}  // namespace

// §4.7 live: offsets sent with the calibration command move Perception's camera pose from the next
// cycle, are saved (kinematics.offsetsfile, by default <config-dir>/<robot>-camera-offsets.cfg)
// and read back by the next runswift; a bad one is refused, the command line wins over the file.
TEST(OffNaoRunswift, CameraOffsetsSentFromOffNaoApplyAtOnceAndSurviveARestart) {
  const fs::path dir = fs::temp_directory_path() / ("rs-offnao-calib-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "config");
  const fs::path saved = dir / "config" / "testbot-camera-offsets.cfg";
  const auto start = [&](std::uint16_t port, std::vector<std::string> extra) {
    std::vector<std::string> args = {
        RUNSWIFT_PATH, "--config-dir", (dir / "config").string(), "--robot", "testbot", "--touch", "Null", "--effector",
        "Null", "--camera", "none", "--debug.logpath", (dir / "log").string(), "--speech.output", "log",
        "--debug.gamecontroller", "false", "--debug.naotransmitter", "false", "--debug.naoreceiver", "false",
        "--debug.shutdowntime", "20", "--offnao.port", std::to_string(port), "--offnao.secret", "e2e"};
    args.insert(args.end(), extra.begin(), extra.end());
    return std::make_unique<testsupport::ChildProcess>(args, dir / "runswift.out");
  };
  std::array<float, 9> before{}, after{};
  {
    const std::uint16_t port = freeTcpPort();
    auto rs = start(port, {});
    ASSERT_TRUE(rs->started());
    Client c(port);
    ASSERT_TRUE(c.connected()) << "no Off-Nao transmitter on port " << port << ":\n" << rs->output();
    ASSERT_EQ(c.receive().value("type", ""), "hello") << rs->output();
    ASSERT_TRUE(c.send(json{{"type", "subscribe"}, {"parts", {"perception"}}, {"rateHz", 10}}));
    ASSERT_TRUE(c.receiveType("reply").value("ok", false)) << rs->output();
    before = topCameraRotation(c);
    json r = c.command("calibration", {{"cameraoffsetYtop", 50}});
    EXPECT_FALSE(r.value("ok", true));
    EXPECT_NE(r.value("reason", "").find("bad field: calibration cameraoffsetYtop is not an angle"), std::string::npos) << r.dump();
    r = c.command("calibration", {{"cameraoffsetYtop", 4.0}, {"cameraoffsetXbottom", -1.5}});
    ASSERT_TRUE(r.value("ok", false)) << r.dump() << "\n" << rs->output();
    EXPECT_NE(r.value("reason", "").find("top yaw 0.00 pitch 4.00, bottom yaw -1.50 pitch 0.00 deg, applied, saved to " +
                                         saved.string()),
              std::string::npos)
        << r.dump();
    // A relative change on top of it (Off-Nao's tab sends what it previewed over the streamed pose).
    r = c.command("calibration", {{"cameraoffsetYtop", 1.0}, {"relative", true}});
    ASSERT_TRUE(r.value("ok", false)) << r.dump() << "\n" << rs->output();
    EXPECT_NE(r.value("reason", "").find("top yaw 0.00 pitch 5.00"), std::string::npos) << r.dump();
    // Records already queued may still be of the old pose: the newest one after a short wait.
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    for (int i = 0; i < 5; ++i) after = topCameraRotation(c);
    EXPECT_NEAR(degreesBetween(before, after), 5.0, 0.05);
    rs->signal(SIGTERM);
    ASSERT_EQ(rs->wait(30'000), 0) << rs->output();
  }
  ASSERT_TRUE(fs::exists(saved));
  const std::string text = testsupport::readText(saved);
  EXPECT_NE(text.find("cameraoffsetYtop=5.0000"), std::string::npos) << text;
  for (const auto& e : fs::directory_iterator(dir / "config"))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  // A runswift started with `extra` streams the top camera at `want`.
  const auto expectTopCameraOnStart = [&](std::vector<std::string> extra, const std::array<float, 9>& want) {
    const std::uint16_t port = freeTcpPort();
    auto rs = start(port, std::move(extra));
    ASSERT_TRUE(rs->started());
    Client c(port);
    ASSERT_TRUE(c.connected()) << "no Off-Nao transmitter on port " << port << ":\n" << rs->output();
    ASSERT_EQ(c.receive().value("type", ""), "hello") << rs->output();
    ASSERT_TRUE(c.send(json{{"type", "subscribe"}, {"parts", {"perception"}}, {"rateHz", 10}}));
    EXPECT_NEAR(degreesBetween(want, topCameraRotation(c)), 0.0, 0.05);
    rs->signal(SIGTERM);
    ASSERT_EQ(rs->wait(30'000), 0) << rs->output();
  };
  expectTopCameraOnStart({}, after);                                        // the saved offsets
  expectTopCameraOnStart({"--kinematics.cameraoffsetYtop", "0"}, before);  // the command line over them
  // A damaged saved file: runswift refuses to start, naming the file and the line.
  std::ofstream(saved) << "[kinematics]\ncameraoffsetYtop=far\n";
  auto bad = start(freeTcpPort(), {});
  EXPECT_EQ(bad->wait(30'000), 2);
  EXPECT_NE(bad->output().find(saved.string() + ":2: kinematics.cameraoffsetYtop = 'far'"), std::string::npos)
      << bad->output();
  fs::remove_all(dir);
}
