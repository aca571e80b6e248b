// offnao: the desktop debugging tool (§3.2.2, issue 18; utils/offnao/README.md).
//   offnao [--connect HOST:PORT] [--secret S] [--rate HZ] [--open FILE] [--frame N]
//          [--colour-table FILE] [--offsets-file FILE]
//          [--screenshot-dir DIR [--tab all|NAME,...]] [--frames N] [--seconds S] [--keys KEYS]
//          [--autotune START]
// The scripted mode (--screenshot-dir): opens the recording (at --frame) or waits for --frames
// camera frames from the stream (at most --seconds; --frames 0: for --seconds), shows each tab,
// saves a PNG of each, prints what it received (frames/s, MB/s) and exits: 0 if everything asked
// for was there, 1 if not, 2 on bad arguments. --autotune START (live, scripted): at the first
// frame, sets the camera controls START names ("exposure=60,gain=64", "-": none) on the robot and
// runs the Camera tab's Auto Tune for --seconds (or until it is done), then prints its trials, the
// entropy it started from and the best, and the best settings.
#include <QApplication>
#include <QElapsedTimer>
#include <QTimer>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <utility>
#include <vector>
#include <stdexcept>
#include <string>

#include "MainWindow.hpp"

namespace {

int usage(const std::string& why) {
  std::fprintf(stderr,
               "offnao: %s\n"
               "usage: offnao [--connect HOST:PORT] [--secret S] [--rate HZ] [--open FILE] [--frame N]\n"
               "              [--colour-table FILE] [--offsets-file FILE]\n"
               "              [--screenshot-dir DIR [--tab all|overview,vision,...]] [--frames N] [--seconds S]\n"
               "              [--keys KEYS]   (remote-control keys held from the start, e.g. RW)\n"
               "              [--autotune START]   (live: Auto Tune from START, e.g. exposure=60,gain=64 or -)\n",
               why.c_str());
  return 2;
}

double number(const std::string& opt, const std::string& v, double lo, double hi) {
  try {
    std::size_t used = 0;
    const double d = std::stod(v, &used);
    if (used == v.size() && d >= lo && d <= hi) return d;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument(opt + ": \"" + v + "\" is not a number in " + std::to_string(lo) + ".." + std::to_string(hi));
}

std::vector<std::string> splitTabs(const std::string& s) {
  if (s == "all") return offnao::tool::MainWindow::tabNames();
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t comma = s.find(',', start);
    const std::string t = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto& names = offnao::tool::MainWindow::tabNames();
    if (std::find(names.begin(), names.end(), t) == names.end())
      throw std::invalid_argument("--tab: no tab \"" + t + "\" (all, overview, vision, calibration, graph, kinematics, camera)");
    out.push_back(t);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// "name=value,name=value" ("-" or "": none).
std::vector<std::pair<std::string, int>> parseControls(const std::string& s) {
  std::vector<std::pair<std::string, int>> out;
  if (s.empty() || s == "-") return out;
  std::size_t at = 0;
  while (at <= s.size()) {
    const std::size_t comma = std::min(s.find(',', at), s.size());
    const std::string item = s.substr(at, comma - at);
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("--autotune: \"" + item + "\" is not name=value");
    out.emplace_back(item.substr(0, eq), static_cast<int>(number("--autotune " + item.substr(0, eq), item.substr(eq + 1),
                                                                 -1e6, 1e6)));
    at = comma + 1;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);  // takes Qt's own options (-platform ...) out of argv
  const QStringList args = QApplication::arguments();
  offnao::tool::WindowOptions options;
  std::string open, connect, shotDir, tabs = "all", keys;
  std::size_t frame = 0, wantFrames = 1;
  std::optional<std::vector<std::pair<std::string, int>>> autotune;
  double seconds = 10;
  try {
    for (int i = 1; i < args.size(); ++i) {
      const std::string a = args[i].toStdString();
      const bool hasValue = i + 1 < args.size();
      const auto value = [&]() -> std::string {
        if (!hasValue) throw std::invalid_argument(a + " needs a value");
        return args[++i].toStdString();
      };
      if (a == "--open") open = value();
      else if (a == "--connect") connect = value();
      else if (a == "--secret") options.secret = value();
      else if (a == "--rate") options.rateHz = number(a, value(), 0, 30);
      else if (a == "--colour-table") options.colourTable = value();
      else if (a == "--offsets-file") options.offsetsFile = value();
      else if (a == "--screenshot-dir") shotDir = value();
      else if (a == "--tab") tabs = value();
      else if (a == "--keys") keys = value();
      else if (a == "--autotune") autotune = parseControls(value());
      else if (a == "--frame") frame = static_cast<std::size_t>(number(a, value(), 0, 1e9));
      else if (a == "--frames") wantFrames = static_cast<std::size_t>(number(a, value(), 0, 1e9));
      else if (a == "--seconds") seconds = number(a, value(), 0.1, 1e6);
      else if (a == "--help" || a == "-h") return usage("help"), 0;
      else throw std::invalid_argument("unknown argument \"" + a + "\"");
    }
    splitTabs(tabs);
  } catch (const std::exception& e) {
    return usage(e.what());
  }
  if (!open.empty() && !connect.empty()) return usage("--open and --connect: one source at a time");
  if (autotune && (connect.empty() || shotDir.empty()))
    return usage("--autotune needs --connect (a recording's settings cannot change) and --screenshot-dir");
  QString host;
  quint16 port = 0;
  if (!connect.empty()) {
    const auto colon = connect.rfind(':');
    if (colon == std::string::npos) return usage("--connect: \"" + connect + "\" is not HOST:PORT");
    host = QString::fromStdString(connect.substr(0, colon));
    try {
      port = static_cast<quint16>(number("--connect's port", connect.substr(colon + 1), 1, 65535));
    } catch (const std::exception& e) {
      return usage(e.what());
    }
  }

  offnao::tool::MainWindow w(options);
  if (!w.lastError().empty()) std::fprintf(stderr, "offnao: %s\n", w.lastError().c_str());
  if (!open.empty()) {
    try {
      w.openRecording(open);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "offnao: %s\n", e.what());
      return 1;
    }
    w.showFrame(frame);
  }
  w.show();
  QElapsedTimer clock;
  clock.start();
  if (!connect.empty()) w.connectTo(host, port);
  w.pressKeys(keys);
  if (shotDir.empty()) return app.exec();

  // Scripted: wait for the stream (or take the recording as it is), then the screenshots.
  int rc = 0;
  QTimer poll;
  QObject::connect(&poll, &QTimer::timeout, &app, [&] {
    const bool live = !connect.empty();
    if (autotune && !w.autoTune().started && w.counts().frames > 0) {
      try {
        w.startAutoTune(*autotune);
      } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "offnao: %s\n", e.what());
        poll.stop();
        QApplication::exit(2);
        return;
      }
    }
    // --frames 0: stream for the whole --seconds (the throughput figures); --autotune: until done.
    const bool enough = !live || (autotune ? w.autoTune().done
                                           : wantFrames > 0 && w.counts().frames >= wantFrames);
    if (!enough && clock.elapsed() < static_cast<qint64>(seconds * 1000)) return;
    poll.stop();
    const double s = static_cast<double>(clock.elapsed()) / 1000;
    const auto& c = w.counts();
    if (live) {
      std::printf("offnao: received %llu frames, %llu perception, %llu sensor records, %llu messages, %llu bytes in %.2f s: "
                  "%.1f frames/s, %.2f MB/s; %llu damaged\n",
                  static_cast<unsigned long long>(c.frames), static_cast<unsigned long long>(c.perception),
                  static_cast<unsigned long long>(c.sensors), static_cast<unsigned long long>(c.messages),
                  static_cast<unsigned long long>(c.bytes), s, static_cast<double>(c.frames) / s,
                  static_cast<double>(c.bytes) / s / 1e6, static_cast<unsigned long long>(c.damaged));
      if (!w.state().lastReply.empty()) std::printf("offnao: last reply: %s\n", w.state().lastReply.c_str());
      if (w.counts().frames < wantFrames) {
        std::fprintf(stderr, "offnao: %zu frames asked, %llu received in %.1f s%s%s\n", wantFrames,
                     static_cast<unsigned long long>(c.frames), s, w.lastError().empty() ? "" : ": ",
                     w.lastError().c_str());
        rc = 1;
      }
    }
    if (autotune) {
      const auto& t = w.autoTune();
      std::string best;
      for (const auto& ctl : t.best) best += (best.empty() ? "" : ",") + ctl.name + "=" + std::to_string(ctl.value);
      std::printf("offnao: auto tune: %s, %d trials, entropy %.3f -> %.3f bits; best %s\n",
                  !t.started ? "never started (no frame)" : t.done ? "done" : "stopped at --seconds", t.trials,
                  t.startEntropy, t.bestEntropy, best.c_str());
      if (!t.started || t.trials < 2) rc = 1;
    }
    for (const std::string& f : w.screenshots(shotDir, splitTabs(tabs))) std::printf("offnao: wrote %s\n", f.c_str());
    std::fflush(stdout);
    QApplication::exit(rc);
  });
  poll.start(20);
  return app.exec() == 0 ? rc : 1;
}
