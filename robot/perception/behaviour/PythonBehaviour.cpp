#include "perception/behaviour/PythonBehaviour.hpp"

#include <pybind11/embed.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "perception/behaviour/FolderWatcher.hpp"
#include "types/FieldGeometry.hpp"
#include "utils/llog.hpp"
#include "utils/speech.hpp"

namespace py = pybind11;

namespace {

constexpr std::size_t kTimesKept = 65536;
constexpr rstime::Microseconds kSlowSpeechGapUs = 10'000'000;

// Binds an enum whose names come from its C++ name() function: every value from 0 up to the
// first one name() does not know (its "UNKNOWN"/"INVALID"), so a new enumerator reaches Python
// without an edit here.
template <typename E, typename NameFn>
void bindEnum(py::module_& m, const char* pyName, NameFn nameOf, int count = -1) {
  py::enum_<E> e(m, pyName);
  for (int i = 0; i < (count < 0 ? 256 : count); ++i) {
    const std::string n(nameOf(static_cast<E>(i)));
    if (count < 0 && (n == "UNKNOWN" || n == "INVALID")) break;
    e.value(n.c_str(), static_cast<E>(i));
  }
}

template <typename T, std::size_t N>
py::list toList(const std::array<T, N>& a, std::size_t n = N) {
  py::list l;
  for (std::size_t i = 0; i < std::min(n, N); ++i) l.append(py::cast(a[i]));
  return l;
}

}  // namespace

// The module Python behaviours import as `robot` (§3.3.1's static module "Robot").
PYBIND11_EMBEDDED_MODULE(robot, m) {
  m.doc() = "runswift's C++ types and constants, bound from their C++ definitions";
  using Body = ActionCommand::Body;

  // ActionCommand (§6.3.1).
  bindEnum<Body::ActionType>(m, "ActionType", [](Body::ActionType t) { return ActionCommand::name(t); },
                             Body::NUMBER_OF_ACTION_TYPES);
  m.def("priority", [](Body::ActionType t) { return ActionCommand::priority(t); });
  py::class_<Body>(m, "Body")
      .def(py::init<>())
      .def_readwrite("actionType", &Body::actionType)
      .def_readwrite("forward", &Body::forward)
      .def_readwrite("left", &Body::left)
      .def_readwrite("turn", &Body::turn)
      .def_readwrite("power", &Body::power);
  py::class_<ActionCommand::Head>(m, "Head")
      .def(py::init<>())
      .def_readwrite("yaw", &ActionCommand::Head::yaw)
      .def_readwrite("pitch", &ActionCommand::Head::pitch)
      .def_readwrite("yawSpeed", &ActionCommand::Head::yawSpeed)
      .def_readwrite("pitchSpeed", &ActionCommand::Head::pitchSpeed)
      .def_readwrite("isRelative", &ActionCommand::Head::isRelative);
  py::class_<ActionCommand::Rgb>(m, "Rgb")
      .def(py::init<>())
      .def(py::init([](bool r, bool g, bool b) { return ActionCommand::Rgb{r, g, b}; }))
      .def_readwrite("red", &ActionCommand::Rgb::red)
      .def_readwrite("green", &ActionCommand::Rgb::green)
      .def_readwrite("blue", &ActionCommand::Rgb::blue);
  py::class_<ActionCommand::LED>(m, "LED")
      .def(py::init<>())
      .def_readwrite("leftEar", &ActionCommand::LED::leftEar)
      .def_readwrite("rightEar", &ActionCommand::LED::rightEar)
      .def_readwrite("leftEye", &ActionCommand::LED::leftEye)
      .def_readwrite("rightEye", &ActionCommand::LED::rightEye)
      .def_readwrite("chestButton", &ActionCommand::LED::chestButton)
      .def_readwrite("leftFoot", &ActionCommand::LED::leftFoot)
      .def_readwrite("rightFoot", &ActionCommand::LED::rightFoot);
  py::class_<ActionCommand::All>(m, "All")
      .def(py::init<>())
      .def_readwrite("body", &ActionCommand::All::body)
      .def_readwrite("head", &ActionCommand::All::head)
      .def_readwrite("leds", &ActionCommand::All::leds);

  bindEnum<kinematics::Camera>(m, "Camera", [](kinematics::Camera c) { return kinematics::cameraName(c); }, 2);
  py::class_<behaviour::Request>(m, "Request")
      .def(py::init<>())
      .def_readwrite("command", &behaviour::Request::command)
      .def_readwrite("camera", &behaviour::Request::camera);

  // The body's names (§3.2): joints, sensors, sonar.
  py::list joints, sensors;
  for (const auto n : body::Joints::names) joints.append(std::string(n));
  for (const auto n : body::Sensors::names) sensors.append(std::string(n));
  m.attr("JOINT_NAMES") = joints;
  m.attr("SENSOR_NAMES") = sensors;
  m.attr("SONAR_ECHOES") = body::Sonar::ECHOES;
  m.attr("SONAR_MIN_RANGE") = body::Sonar::MIN_RANGE;
  m.attr("SONAR_MAX_RANGE") = body::Sonar::MAX_RANGE;
  {
    py::list lim;
    for (const auto& l : body::Joints::limits) lim.append(py::make_tuple(l.min, l.max));
    m.attr("JOINT_LIMITS") = lim;
  }

  // The field (FieldGeometry.hpp), mm.
  py::module_ f = m.def_submodule("field", "the SPL field of FieldGeometry.hpp, mm");
#define RS_FIELD(NAME) f.attr(#NAME) = field::NAME
  RS_FIELD(LINE_WIDTH); RS_FIELD(LENGTH); RS_FIELD(WIDTH); RS_FIELD(LENGTH_OFFSET);
  RS_FIELD(WIDTH_OFFSET); RS_FIELD(GOAL_BOX_WIDTH); RS_FIELD(GOAL_BOX_LENGTH);
  RS_FIELD(MARKER_SIZE); RS_FIELD(MARKER_CENTER_X); RS_FIELD(CENTER_CIRCLE_DIAMETER);
  RS_FIELD(GOAL_POST_DIAMETER); RS_FIELD(GOAL_BAR_DIAMETER); RS_FIELD(GOAL_POST_HEIGHT);
  RS_FIELD(GOAL_WIDTH); RS_FIELD(GOAL_SUPPORT_SIZE); RS_FIELD(BALL_RADIUS); RS_FIELD(HALF_LINE);
  RS_FIELD(GOAL_LINE_X); RS_FIELD(SIDE_LINE_Y); RS_FIELD(GOAL_BOX_X); RS_FIELD(GOAL_BOX_Y);
  RS_FIELD(CENTER_CIRCLE_RADIUS); RS_FIELD(GOAL_POST_X); RS_FIELD(GOAL_POST_Y);
  RS_FIELD(FULL_LENGTH); RS_FIELD(FULL_WIDTH);
#undef RS_FIELD

  // The GameController's view (GameInfo.hpp).
  bindEnum<gc::GameState>(m, "GameState", [](gc::GameState s) { return gc::name(s); });
  bindEnum<gc::GamePhase>(m, "GamePhase", [](gc::GamePhase s) { return gc::name(s); });
  bindEnum<gc::Kickoff>(m, "Kickoff", [](gc::Kickoff s) { return gc::name(s); });
  bindEnum<gc::TeamColour>(m, "TeamColour", [](gc::TeamColour s) { return gc::name(s); });
  bindEnum<gc::SetPlay>(m, "SetPlay", [](gc::SetPlay s) { return gc::name(s); });
  bindEnum<gc::Source>(m, "Source", [](gc::Source s) { return gc::name(s); });
  py::class_<gc::GameInfo>(m, "GameInfo")
      .def_readonly("source", &gc::GameInfo::source)
      .def_readonly("state", &gc::GameInfo::state)
      .def_readonly("phase", &gc::GameInfo::phase)
      .def_readonly("setPlay", &gc::GameInfo::setPlay)
      .def_readonly("setPlayOurs", &gc::GameInfo::setPlayOurs)
      .def_readonly("firstHalf", &gc::GameInfo::firstHalf)
      .def_readonly("kickoff", &gc::GameInfo::kickoff)
      .def_readonly("secsRemaining", &gc::GameInfo::secsRemaining)
      .def_readonly("ourTeam", &gc::GameInfo::ourTeam)
      .def_readonly("ourColour", &gc::GameInfo::ourColour)
      .def_readonly("ourScore", &gc::GameInfo::ourScore)
      .def_readonly("opponentScore", &gc::GameInfo::opponentScore)
      .def_readonly("goalkeeper", &gc::GameInfo::goalkeeper)
      .def_readonly("penalised", &gc::GameInfo::penalised)
      .def_readonly("penalty", &gc::GameInfo::penalty)
      .def_readonly("secsTillUnpenalised", &gc::GameInfo::secsTillUnpenalised)
      .def_readonly("manualRequestPending", &gc::GameInfo::manualRequestPending)
      .def_readonly("manualRequestPenalise", &gc::GameInfo::manualRequestPenalise);

  // Coordinates (Appendix A) and what localisation publishes (chapter 5).
  py::class_<AbsCoord>(m, "AbsCoord")
      .def_readonly("x", &AbsCoord::x)
      .def_readonly("y", &AbsCoord::y)
      .def_readonly("theta", &AbsCoord::theta)
      .def_property_readonly("var", [](const AbsCoord& c) { return toList(c.var); });
  py::class_<RRCoord>(m, "RRCoord")
      .def_readonly("distance", &RRCoord::distance)
      .def_readonly("heading", &RRCoord::heading)
      .def_property_readonly("x", &RRCoord::x)
      .def_property_readonly("y", &RRCoord::y)
      .def_property_readonly("var", [](const RRCoord& c) { return toList(c.var); });
  py::class_<loc::BallEstimate>(m, "BallEstimate")
      .def_readonly("valid", &loc::BallEstimate::valid)
      .def_readonly("x", &loc::BallEstimate::x)
      .def_readonly("y", &loc::BallEstimate::y)
      .def_readonly("vx", &loc::BallEstimate::vx)
      .def_readonly("vy", &loc::BallEstimate::vy)
      .def_readonly("seenUs", &loc::BallEstimate::seenUs)
      .def_property_readonly("var", [](const loc::BallEstimate& b) { return toList(b.var); });
  py::class_<loc::RobotRelativeBall>(m, "RobotRelativeBall")
      .def_readonly("valid", &loc::RobotRelativeBall::valid)
      .def_readonly("x", &loc::RobotRelativeBall::x)
      .def_readonly("y", &loc::RobotRelativeBall::y)
      .def_readonly("vx", &loc::RobotRelativeBall::vx)
      .def_readonly("vy", &loc::RobotRelativeBall::vy)
      .def_readonly("framesSinceSeen", &loc::RobotRelativeBall::framesSinceSeen)
      .def_readonly("seenUs", &loc::RobotRelativeBall::seenUs);
  py::class_<loc::Obstacle>(m, "Obstacle")
      .def_readonly("x", &loc::Obstacle::x)
      .def_readonly("y", &loc::Obstacle::y)
      .def_readonly("var", &loc::Obstacle::var)
      .def_readonly("lostCount", &loc::Obstacle::lostCount)
      .def_readonly("seenCount", &loc::Obstacle::seenCount)
      .def_readonly("fromSonar", &loc::Obstacle::fromSonar);
  py::class_<loc::LocalisationState>(m, "LocalisationState")
      .def_readonly("pose", &loc::LocalisationState::pose)
      .def_readonly("converged", &loc::LocalisationState::converged)
      .def_readonly("kidnapFactor", &loc::LocalisationState::kidnapFactor)
      .def_readonly("ballRr", &loc::LocalisationState::ballRr)
      .def_readonly("ballEgo", &loc::LocalisationState::ballEgo)
      .def_readonly("ballTeam", &loc::LocalisationState::ballTeam)
      .def_property_readonly("obstacles", [](const loc::LocalisationState& s) {
        return toList(s.obstacles, static_cast<std::size_t>(std::max(0, s.numObstacles)));
      });

  // Vision (§4.12-4.15): the newest frame's ball and robots.
  py::class_<vision::BallDetection>(m, "BallDetection")
      .def_readonly("centreU", &vision::BallDetection::centreU)
      .def_readonly("centreV", &vision::BallDetection::centreV)
      .def_readonly("radiusPx", &vision::BallDetection::radiusPx)
      .def_readonly("rr", &vision::BallDetection::rr)
      .def_readonly("rrValid", &vision::BallDetection::rrValid);
  py::class_<vision::RobotDetection>(m, "RobotDetection")
      .def_readonly("rr", &vision::RobotDetection::rr)
      .def_readonly("rrValid", &vision::RobotDetection::rrValid);
  py::class_<vision::VisionFrame>(m, "VisionFrame")
      .def_readonly("camera", &vision::VisionFrame::camera)
      .def_readonly("timestampUs", &vision::VisionFrame::timestampUs)
      .def_readonly("ballSeen", &vision::VisionFrame::ballSeen)
      .def_readonly("ball", &vision::VisionFrame::ball)
      .def_readonly("numPosts", &vision::VisionFrame::numPosts)
      .def_property_readonly("robots", [](const vision::VisionFrame& v) {
        return toList(v.robots, static_cast<std::size_t>(std::max(0, v.numRobots)));
      });

  py::class_<SensorValues>(m, "SensorValues")
      .def_property_readonly("jointAngles", [](const SensorValues& s) { return toList(s.jointAngles); })
      .def_property_readonly("jointTemperatures", [](const SensorValues& s) { return toList(s.jointTemperatures); })
      .def_property_readonly("sensors", [](const SensorValues& s) { return toList(s.sensors); })
      .def_property_readonly("sonar", [](const SensorValues& s) { return toList(s.sonar); })
      .def("totalFootWeight", &SensorValues::totalFootWeight);
  py::class_<Odometry>(m, "Odometry")
      .def_readonly("forward", &Odometry::forward)
      .def_readonly("left", &Odometry::left)
      .def_readonly("turn", &Odometry::turn);
  py::class_<ButtonPresses>(m, "ButtonPresses")
      .def_readonly("chestClicks", &ButtonPresses::chestClicks)
      .def_readonly("gestures", &ButtonPresses::gestures);
  py::class_<behaviour::Mate>(m, "Mate")
      .def_readonly("present", &behaviour::Mate::present)
      .def_readonly("player", &behaviour::Mate::player)
      .def_readonly("pose", &behaviour::Mate::pose)
      .def_readonly("ballKnown", &behaviour::Mate::ballKnown)
      .def_readonly("ballX", &behaviour::Mate::ballX)
      .def_readonly("ballY", &behaviour::Mate::ballY)
      .def_readonly("ballDistance", &behaviour::Mate::ballDistance)
      .def_readonly("ballHeading", &behaviour::Mate::ballHeading)
      .def_readonly("ballAgeS", &behaviour::Mate::ballAgeS)
      .def_readonly("ageS", &behaviour::Mate::ageS)
      .def_readonly("action", &behaviour::Mate::action)
      .def_readonly("fallen", &behaviour::Mate::fallen)
      .def_readonly("penalised", &behaviour::Mate::penalised);
  py::class_<behaviour::Snapshot>(m, "Snapshot")
      .def_readonly("nowUs", &behaviour::Snapshot::nowUs)
      .def_readonly("cycle", &behaviour::Snapshot::cycle)
      .def_readonly("playerNumber", &behaviour::Snapshot::playerNumber)
      .def_readonly("teamNumber", &behaviour::Snapshot::teamNumber)
      .def_readonly("sensors", &behaviour::Snapshot::sensors)
      .def_readonly("activeAction", &behaviour::Snapshot::activeAction)
      .def_readonly("odometry", &behaviour::Snapshot::odometry)
      .def_readonly("buttons", &behaviour::Snapshot::buttons)
      .def_readonly("newFrame", &behaviour::Snapshot::newFrame)
      .def_readonly("vision", &behaviour::Snapshot::vision)
      .def_readonly("localisation", &behaviour::Snapshot::localisation)
      .def_readonly("game", &behaviour::Snapshot::game)
      .def_readonly("lastCommand", &behaviour::Snapshot::lastCommand)
      .def_property_readonly("cameraHeightsMm",
                             [](const behaviour::Snapshot& s) {
                               return py::make_tuple(s.geometry.camera[0].heightMm(), s.geometry.camera[1].heightMm());
                             })
      .def_property_readonly("mates", [](const behaviour::Snapshot& s) {
        py::list l;
        for (std::size_t p = 1; p < s.mates.size(); ++p)
          if (s.mates[p].present) l.append(s.mates[p]);
        return l;
      });
}

namespace behaviour {

namespace {
std::atomic<bool> g_interpreterExists{false};
}

PythonInterpreter::PythonInterpreter() {
  if (g_interpreterExists.exchange(true))
    throw std::logic_error("behaviour: a second Python interpreter was requested; runswift has one per process");
  py::initialize_interpreter(false);  // runswift owns the signals, not Python
  {
    py::module_ sys = py::module_::import("sys");
    sys.attr("dont_write_bytecode") = true;  // no stale .pyc beside a file edited in the same second
  }
  PyEval_SaveThread();  // release the GIL: each tick takes it (see PythonBehaviour.hpp)
}

bool PythonInterpreter::exists() { return g_interpreterExists.load(); }

PythonInterpreter& processInterpreter() {
  static PythonInterpreter* interpreter = new PythonInterpreter();  // never finalised, see the header
  return *interpreter;
}

// The skill is a plain PyObject* (a strong reference): a pybind11 object as a member would give
// this struct, nested in a class of default visibility, a field of pybind11's hidden visibility.
struct PythonBehaviour::Py {
  explicit Py(const std::string& folder) : watcher(folder) {}
  ~Py() { reset(); }  // with the GIL held
  Py(const Py&) = delete;
  Py& operator=(const Py&) = delete;
  void set(py::object o) {
    reset();
    skill = o.release().ptr();
  }
  void reset() {
    Py_XDECREF(skill);
    skill = nullptr;
  }
  py::object get() const { return py::reinterpret_borrow<py::object>(skill); }
  FolderWatcher watcher;
  PyObject* skill = nullptr;
};

namespace {
// Every behaviour folder this process has loaded from (the GIL guards it). A PythonBehaviour
// built after another (a rebuilt Perception module, a test) must not find the other folder's
// modules in sys.modules or on sys.path.
std::vector<std::string> g_roots;

// §3.3.1 reload: every module loaded from a behaviour folder is dropped from sys.modules, and
// `root` alone is on sys.path, so the next import reads every skill and helper afresh
// (importlib.reload of one module would keep the others' old code). Needs the GIL.
void forgetBehaviourModules(const std::string& root) {
  if (std::find(g_roots.begin(), g_roots.end(), root) == g_roots.end()) g_roots.push_back(root);
  py::module_ sys = py::module_::import("sys");
  py::list path = sys.attr("path");
  py::list keep;
  for (const auto& p : path) {
    const std::string s = py::str(p).cast<std::string>();
    if (std::find(g_roots.begin(), g_roots.end(), s) == g_roots.end()) keep.append(p);
  }
  keep.insert(0, root);
  sys.attr("path") = keep;
  py::dict modules = sys.attr("modules");
  py::list drop;
  for (const auto& item : modules) {
    py::object mod = py::reinterpret_borrow<py::object>(item.second);
    if (!py::hasattr(mod, "__file__")) continue;
    py::object file = mod.attr("__file__");
    if (file.is_none()) continue;
    const std::string f = file.cast<std::string>();
    for (const std::string& r : g_roots)
      if (f.compare(0, r.size() + 1, r + "/") == 0) {
        drop.append(item.first);
        break;
      }
  }
  for (const auto& k : drop) PyDict_DelItem(modules.ptr(), k.ptr());
}

// The Python error in flight as text with its traceback (pybind11's what() has no traceback).
std::string describe(py::error_already_set& e) {
  try {
    py::module_ tb = py::module_::import("traceback");
    py::list lines = tb.attr("format_exception")(e.type(), e.value(), e.trace());
    std::string out;
    for (const auto& l : lines) out += l.cast<std::string>();
    return out;
  } catch (...) {
    return e.what();
  }
}
}  // namespace

PythonBehaviour::PythonBehaviour(const BehaviourConfig& config, int playerNumber, int teamNumber)
    : config_(config), playerNumber_(playerNumber), teamNumber_(teamNumber) {
  validate(config_);
  processInterpreter();
  times_.reserve(kTimesKept);
  py::gil_scoped_acquire gil;
  py_ = std::make_unique<Py>(config_.path);
  load();
}

PythonBehaviour::~PythonBehaviour() {
  py::gil_scoped_acquire gil;
  py_.reset();
}

void PythonBehaviour::load() {
  // Called with the GIL held: forget the old modules, import the bridge afresh, make the skill.
  std::string root = std::filesystem::absolute(config_.path).lexically_normal().string();
  while (root.size() > 1 && root.back() == '/') root.pop_back();
  try {
    forgetBehaviourModules(root);
    py::module_::import("importlib").attr("invalidate_caches")();
    py::module_ bridge = py::module_::import("bridge");
    // behaviour.trace goes as keywords, only when asked for: a folder's bridge that knows
    // nothing of traces (make(skill, player, team)) loads as before.
    py::object make = bridge.attr("make");
    if (config_.trace.empty())
      py_->set(make(config_.skill, playerNumber_, teamNumber_));
    else
      py_->set(make(config_.skill, playerNumber_, teamNumber_, py::arg("trace") = config_.trace,
                    py::arg("trace_max_bytes") = config_.traceMaxKb * 1024));
  } catch (py::error_already_set& e) {
    py_->reset();
    fail("cannot load " + config_.skill + " from " + root, describe(e));
    return;
  } catch (const std::exception& e) {  // a pybind11 cast of what the folder's modules hold
    py_->reset();
    fail("cannot load " + config_.skill + " from " + root, e.what());
    return;
  }
  ++stats_.loads;
  llog(INFO) << "behaviour: loaded " << config_.skill << " from " << root << " (load " << stats_.loads << ")";
  healthy_ = true;  // "restored" is said after its first good tick, not yet
  lastError_.clear();
}

void PythonBehaviour::fail(const std::string& what, const std::string& detail) {
  ++stats_.errors;
  healthy_ = false;
  lastError_ = what + ": " + detail;
  llog(ERROR) << "behaviour: " << what << "; standing until a good file arrives\n" << detail;
  if (!errorSpoken_) {  // once per broken spell (until a tick succeeds): nobody may touch a laptop
    SAY("behaviour error");
    errorSpoken_ = true;
  }
}

Request PythonBehaviour::safeRequest(kinematics::Camera camera) {
  Request r;
  r.command.body.actionType = ActionCommand::Body::STAND;
  r.command.head.isRelative = true;  // +0, +0: the head stays where it is
  r.command.head.yaw = 0;
  r.command.head.pitch = 0;
  r.command.leds.leftEye = r.command.leds.rightEye = {true, false, false};
  r.camera = camera;
  return r;
}

Request PythonBehaviour::tick(const Snapshot& snapshot) {
  py::gil_scoped_acquire gil;
  // Reload once the burst of changes is over (an editor's save is several events, and a
  // half-written file would only be a syntax error).
  if (py_->watcher.changed()) {
    if (!reloadPending_) {
      const auto& c = py_->watcher.lastChanges();
      llog(INFO) << "behaviour: " << (c.empty() ? std::string("?") : c.front())
                 << (c.size() > 1 ? " and others" : "") << " changed";
    }
    reloadPending_ = true;
  } else if (reloadPending_) {
    reloadPending_ = false;
    load();
  }

  Request out;
  bool ran = false;
  if (healthy_) {
    const rstime::Microseconds start = rstime::nowUs();
    try {
      py::object r = py_->get().attr("tick")(snapshot);
      out = r.cast<Request>();
      ran = true;
      if (errorSpoken_) {  // the first good tick after a broken spell
        llog(INFO) << "behaviour: " << config_.skill << " running again";
        SAY("behaviour restored");
        errorSpoken_ = false;
      }
    } catch (py::error_already_set& e) {
      fail("exception in " + config_.skill + ".tick", describe(e));
    } catch (const py::cast_error& e) {
      fail(config_.skill + ".tick returned something other than a robot.Request", e.what());
    } catch (const std::exception& e) {
      fail("error in " + config_.skill + ".tick", e.what());
    }
    const rstime::Microseconds elapsed = rstime::nowUs() - start;
    ++stats_.ticks;
    stats_.maxTickUs = std::max(stats_.maxTickUs, elapsed);
    if (times_.size() < kTimesKept) {
      times_.push_back(elapsed);
    } else {
      times_[timesNext_] = elapsed;
      timesNext_ = (timesNext_ + 1) % kTimesKept;
    }
    const auto maxUs = static_cast<rstime::Microseconds>(config_.maxTickMs * 1000);
    if (elapsed > maxUs) {  // as the thread watcher reports a module's overrun
      ++stats_.overruns;
      llog(WARNING) << "behaviour: Python tick took " << elapsed << " us, expected at most " << maxUs << " us";
      if (elapsed > 2 * maxUs && start - lastSlowSpokenUs_ > kSlowSpeechGapUs) {
        SAY("behaviour is running slow");
        lastSlowSpokenUs_ = start;
      }
    }
  }
  if (!ran) {
    ++stats_.safeTicks;
    out = safeRequest(camera_);
  }
  camera_ = out.camera;
  if (out.command.body.actionType != loggedAction_) {
    llog(INFO) << "behaviour: body " << ActionCommand::name(out.command.body.actionType)
               << (ran ? "" : " (safe command)");
    loggedAction_ = out.command.body.actionType;
  }
  return out;
}

std::vector<rstime::Microseconds> PythonBehaviour::recentTickTimesUs() const {
  std::vector<rstime::Microseconds> v;
  v.reserve(times_.size());
  for (std::size_t i = 0; i < times_.size(); ++i) v.push_back(times_[(timesNext_ + i) % times_.size()]);
  return v;
}

}  // namespace behaviour
