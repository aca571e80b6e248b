#include "recording/RecordCodec.hpp"

#include <ctime>
#include <type_traits>

#include "recording/RecordingFormat.hpp"

namespace recording {
namespace {

[[noreturn]] void bad(const char* key, const char* want) {
  throw FieldError(std::string("field '") + key + "' is not " + want);
}

// The object under `key`, or null when absent (the defaults stay).
const json* objectAt(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return nullptr;
  if (!it->is_object()) bad(key, "a map");
  return &*it;
}

template <typename T>
void scalar(const json& v, const char* key, T& out) {
  if constexpr (std::is_same_v<T, bool>) {
    if (!v.is_boolean()) bad(key, "true or false");
    out = v.get<bool>();
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!v.is_number()) bad(key, "a number");
    out = static_cast<T>(v.get<double>());
  } else if constexpr (std::is_enum_v<T>) {
    if (!v.is_number_integer()) bad(key, "an integer");
    out = static_cast<T>(static_cast<std::underlying_type_t<T>>(v.get<std::int64_t>()));
  } else {
    static_assert(std::is_integral_v<T>);
    if (!v.is_number_integer()) bad(key, "an integer");
    if (v.is_number_unsigned())
      out = static_cast<T>(v.get<std::uint64_t>());
    else
      out = static_cast<T>(v.get<std::int64_t>());
  }
}

template <typename T>
void get(const json& j, const char* key, T& out) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return;
  scalar(*it, key, out);
}

// An enum stored as its number, only if it names one of the `count` values (a newer writer's
// value this reader does not know keeps the default).
template <typename E>
void getEnum(const json& j, const char* key, E& out, int count) {
  int v = static_cast<int>(out);
  get(j, key, v);
  if (v >= 0 && v < count) out = static_cast<E>(v);
}

template <typename T, std::size_t N>
void getArray(const json& j, const char* key, std::array<T, N>& out) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return;
  if (!it->is_array()) bad(key, "an array");
  for (std::size_t i = 0; i < N && i < it->size(); ++i) scalar((*it)[i], key, out[i]);
}

template <typename T, std::size_t N>
json array(const std::array<T, N>& a) {
  json out = json::array();
  for (const T& v : a) out.push_back(v);
  return out;
}

json rr(const RRCoord& c) {
  return json::array({c.distance, c.heading, c.orientation, c.var[0], c.var[1], c.var[2], c.var[3]});
}
void rr(const json& j, const char* key, RRCoord& c) {
  std::array<float, 7> a{c.distance, c.heading, c.orientation, c.var[0], c.var[1], c.var[2], c.var[3]};
  getArray(j, key, a);
  c.distance = a[0];
  c.heading = a[1];
  c.orientation = a[2];
  for (int i = 0; i < 4; ++i) c.var[static_cast<std::size_t>(i)] = a[static_cast<std::size_t>(3 + i)];
}

json abs(const AbsCoord& c) {
  json a = json::array({c.x, c.y, c.theta});
  for (float v : c.var) a.push_back(v);
  return a;
}
void abs(const json& j, const char* key, AbsCoord& c) {
  std::array<float, 12> a{c.x, c.y, c.theta};
  for (std::size_t i = 0; i < 9; ++i) a[3 + i] = c.var[i];
  getArray(j, key, a);
  c.x = a[0];
  c.y = a[1];
  c.theta = a[2];
  for (std::size_t i = 0; i < 9; ++i) c.var[i] = a[3 + i];
}

json box(const vision::ImageBox& b) { return json::array({b.left, b.top, b.right, b.bottom}); }
void box(const json& j, const char* key, vision::ImageBox& b) {
  std::array<int, 4> a{b.left, b.top, b.right, b.bottom};
  getArray(j, key, a);
  b = {a[0], a[1], a[2], a[3]};
}

json transform(const kinematics::RigidTransform& t) {
  json a = json::array();
  for (const auto& row : t.R)
    for (float v : row) a.push_back(v);
  for (float v : {t.t.x, t.t.y, t.t.z}) a.push_back(v);
  return a;
}
void transform(const json& j, const char* key, kinematics::RigidTransform& t) {
  std::array<float, 12> a{};
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) a[3 * r + c] = t.R[r][c];
  a[9] = t.t.x;
  a[10] = t.t.y;
  a[11] = t.t.z;
  getArray(j, key, a);
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) t.R[r][c] = a[3 * r + c];
  t.t = {a[9], a[10], a[11]};
}

// A list of maps into a fixed array and its count.
template <typename T, std::size_t N, typename F>
void list(const json& j, const char* key, std::array<T, N>& out, int& count, F&& decodeOne) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return;
  if (!it->is_array()) bad(key, "an array");
  count = 0;
  for (std::size_t i = 0; i < it->size() && i < N; ++i) {
    if (!(*it)[i].is_object()) bad(key, "an array of maps");
    out[i] = T{};
    decodeOne((*it)[i], out[i]);
    ++count;
  }
}

int rgb(const ActionCommand::Rgb& c) { return (c.red ? 1 : 0) | (c.green ? 2 : 0) | (c.blue ? 4 : 0); }
void rgb(const json& j, const char* key, ActionCommand::Rgb& c) {
  int v = rgb(c);
  get(j, key, v);
  c = {(v & 1) != 0, (v & 2) != 0, (v & 4) != 0};
}

// Each record's fields are named once, in a Fields<T>::visit(io, t), and that one list serves
// both directions: the Encoder writes every field it is shown into a map, the Decoder reads each
// back when present (an absent field keeps its default; a field of the wrong kind is an error
// naming it). io(key, field) for a number, a bool, a fixed array or a coordinate;
// io.enumeration(key, field, count) for an enum stored as its number; io.floats(key, a, b, ...)
// for loose floats stored as one array; io.group(key, f) for a nested map f fills; io.map(key,
// s) for a nested struct; io.items(key, array, count) for a list of structs.
template <typename T>
struct Fields;

template <typename T>
using Plain = std::remove_const_t<T>;

struct Encoder {
  json& j;
  template <typename T>
  void operator()(const char* key, const T& v) {
    static_assert(std::is_arithmetic_v<T>, "a field without its own overload must be a number or a bool");
    j[key] = v;
  }
  template <typename T, std::size_t N>
  void operator()(const char* key, const std::array<T, N>& a) { j[key] = array(a); }
  void operator()(const char* key, const RRCoord& c) { j[key] = rr(c); }
  void operator()(const char* key, const AbsCoord& c) { j[key] = abs(c); }
  void operator()(const char* key, const vision::ImageBox& b) { j[key] = box(b); }
  void operator()(const char* key, const kinematics::RigidTransform& t) { j[key] = transform(t); }
  void operator()(const char* key, const ActionCommand::Rgb& c) { j[key] = rgb(c); }
  template <typename E>
  void enumeration(const char* key, const E& v, int /*count*/) { j[key] = static_cast<int>(v); }
  template <typename... F>
  void floats(const char* key, const F&... f) { j[key] = json::array({f...}); }
  template <typename F>
  void group(const char* key, F&& fill) {
    json o = json::object();
    Encoder sub{o};
    fill(sub);
    j[key] = std::move(o);
  }
  template <typename S>
  void map(const char* key, const S& s) {
    group(key, [&](Encoder& sub) { Fields<Plain<S>>::visit(sub, s); });
  }
  template <typename T, std::size_t N>
  void items(const char* key, const std::array<T, N>& a, int count) {
    json out = json::array();
    for (std::size_t i = 0; static_cast<int>(i) < count && i < N; ++i) {
      json o = json::object();
      Encoder sub{o};
      Fields<T>::visit(sub, a[i]);
      out.push_back(std::move(o));
    }
    j[key] = std::move(out);
  }
};

struct Decoder {
  const json& j;
  template <typename T>
  void operator()(const char* key, T& v) {
    static_assert(std::is_arithmetic_v<T>, "a field without its own overload must be a number or a bool");
    get(j, key, v);
  }
  template <typename T, std::size_t N>
  void operator()(const char* key, std::array<T, N>& a) { getArray(j, key, a); }
  void operator()(const char* key, RRCoord& c) { rr(j, key, c); }
  void operator()(const char* key, AbsCoord& c) { abs(j, key, c); }
  void operator()(const char* key, vision::ImageBox& b) { box(j, key, b); }
  void operator()(const char* key, kinematics::RigidTransform& t) { transform(j, key, t); }
  void operator()(const char* key, ActionCommand::Rgb& c) { rgb(j, key, c); }
  template <typename E>
  void enumeration(const char* key, E& v, int count) { getEnum(j, key, v, count); }
  template <typename... F>
  void floats(const char* key, F&... f) {
    std::array<float, sizeof...(F)> a{f...};
    getArray(j, key, a);
    std::size_t i = 0;
    ((f = a[i++]), ...);
  }
  template <typename F>
  void group(const char* key, F&& fill) {
    if (const json* o = objectAt(j, key)) {
      Decoder sub{*o};
      fill(sub);
    }
  }
  template <typename S>
  void map(const char* key, S& s) {
    group(key, [&](Decoder& sub) { Fields<S>::visit(sub, s); });
  }
  template <typename T, std::size_t N>
  void items(const char* key, std::array<T, N>& a, int& count) {
    list(j, key, a, count, [](const json& o, T& t) {
      Decoder sub{o};
      Fields<T>::visit(sub, t);
    });
  }
};

template <typename T>
json encodeFields(const T& t) {
  json j = json::object();
  Encoder e{j};
  Fields<T>::visit(e, t);
  return j;
}
template <typename T>
void decodeFields(const json& j, T& t) {
  Decoder d{j};
  Fields<T>::visit(d, t);
}

template <>
struct Fields<SensorValues> {
  template <typename IO, typename S>
  static void visit(IO& io, S& s) {
    io("joints", s.jointAngles);
    io("stiffness", s.jointStiffnesses);
    io("temperature", s.jointTemperatures);
    io("current", s.jointCurrents);
    io("sensors", s.sensors);
    io("sonar", s.sonar);
  }
};

template <>
struct Fields<TouchFrame> {  // the sensors' fields in the same map
  template <typename IO, typename F>
  static void visit(IO& io, F& f) {
    Fields<SensorValues>::visit(io, f.sensors);
    io("us", f.timestamp);
    io("seq", f.sequence);
    io("missed", f.missedFrames);
    io("standing", f.standing);
    io("chestClicks", f.buttons.chestClicks);
    io("gestures", f.buttons.gestures);
  }
};

template <>
struct Fields<vision::BallDetection> {
  template <typename IO, typename B>
  static void visit(IO& io, B& b) {
    io("u", b.centreU);
    io("v", b.centreV);
    io("r", b.radiusPx);
    io("rr", b.rr);
    io("rrValid", b.rrValid);
    io("radiusDistanceMm", b.radiusDistanceMm);
    io("edgePoints", b.edgePoints);
  }
};

template <>
struct Fields<vision::PostDetection> {
  template <typename IO, typename P>
  static void visit(IO& io, P& p) {
    io.enumeration("colour", p.colour, vision::NUM_COLOURS);
    io.enumeration("side", p.side, 3);
    io("box", p.box);
    io("bottomSeen", p.bottomSeen);
    io("topSeen", p.topSeen);
    io("distanceFromWidth", p.distanceFromWidth);
    io("rr", p.rr);
  }
};

template <>
struct Fields<vision::FieldEdgeLine> {
  template <typename IO, typename E>
  static void visit(IO& io, E& e) {
    io.floats("t", e.t1, e.t2, e.t3);
    io("inliers", e.inliers);
    io("groundValid", e.groundValid);
    io("rr", e.rr);
  }
};

template <>
struct Fields<vision::FieldLinePoint> {
  template <typename IO, typename P>
  static void visit(IO& io, P& p) {
    io("u", p.u);
    io("v", p.v);
    io("rr", p.rr);
  }
};

template <>
struct Fields<vision::RobotDetection> {
  template <typename IO, typename R>
  static void visit(IO& io, R& r) {
    io.enumeration("team", r.team, vision::NUM_COLOURS);
    io("box", r.box);
    io("touchesBottom", r.touchesBottom);
    io("rrValid", r.rrValid);
    io("rr", r.rr);
  }
};

template <>
struct Fields<vision::VisionFrame> {
  template <typename IO, typename V>
  static void visit(IO& io, V& v) {
    io.enumeration("camera", v.camera, 2);
    io("us", v.timestampUs);
    io("ballSeen", v.ballSeen);
    io.map("ball", v.ball);
    io.items("posts", v.posts, v.numPosts);
    io.items("edges", v.edges, v.numEdges);
    io.items("linePoints", v.linePoints, v.numLinePoints);
    io.items("robots", v.robots, v.numRobots);
  }
};

// What the robot-relative ball and the field balls (own and team) share.
template <typename IO, typename B>
void ballFields(IO& io, B& b) {
  io("valid", b.valid);
  io("x", b.x);
  io("y", b.y);
  io("vx", b.vx);
  io("vy", b.vy);
  io("seenUs", b.seenUs);
}

template <>
struct Fields<loc::RobotRelativeBall> {
  template <typename IO, typename B>
  static void visit(IO& io, B& b) {
    ballFields(io, b);
    io("framesSinceSeen", b.framesSinceSeen);
  }
};

template <>
struct Fields<loc::BallEstimate> {
  template <typename IO, typename B>
  static void visit(IO& io, B& b) {
    ballFields(io, b);
    io("var", b.var);
  }
};

template <>
struct Fields<loc::Obstacle> {
  template <typename IO, typename O>
  static void visit(IO& io, O& o) {
    io("x", o.x);
    io("y", o.y);
    io("var", o.var);
    io("lostCount", o.lostCount);
    io("seenCount", o.seenCount);
    io.enumeration("type", o.type, 3);
    io("fromSonar", o.fromSonar);
  }
};

template <>
struct Fields<loc::LocalisationState> {
  template <typename IO, typename L>
  static void visit(IO& io, L& l) {
    io("pose", l.pose);
    io.enumeration("mode", l.mode, 2);
    io("converged", l.converged);
    io("kidnapFactor", l.kidnapFactor);
    io("particles", l.particles);
    io("poseUs", l.poseUs);
    io.map("ballRr", l.ballRr);
    io.map("ballEgo", l.ballEgo);
    io.map("ballTeam", l.ballTeam);
    io.items("obstacles", l.obstacles, l.numObstacles);
    io("updates", l.updates);
    io("outliers", l.outliers);
    io("rejectedInput", l.rejectedInput);
  }
};

template <>
struct Fields<ActionCommand::All> {
  template <typename IO, typename A>
  static void visit(IO& io, A& a) {
    io.group("body", [&](IO& b) {
      b.enumeration("actionType", a.body.actionType, ActionCommand::Body::NUMBER_OF_ACTION_TYPES);
      b("forward", a.body.forward);
      b("left", a.body.left);
      b("turn", a.body.turn);
      b("power", a.body.power);
    });
    io.group("head", [&](IO& h) {
      h("yaw", a.head.yaw);
      h("pitch", a.head.pitch);
      h("yawSpeed", a.head.yawSpeed);
      h("pitchSpeed", a.head.pitchSpeed);
      h("isRelative", a.head.isRelative);
    });
    io.group("leds", [&](IO& l) {
      l("leftEar", a.leds.leftEar);
      l("rightEar", a.leds.rightEar);
      l("leftEye", a.leds.leftEye);
      l("rightEye", a.leds.rightEye);
      l("chestButton", a.leds.chestButton);
      l("leftFoot", a.leds.leftFoot);
      l("rightFoot", a.leds.rightFoot);
    });
  }
};

template <>
struct Fields<PerceptionRecord> {
  template <typename IO, typename P>
  static void visit(IO& io, P& p) {
    io("us", p.timestampUs);
    io("cycle", p.cycle);
    io("newFrame", p.newFrame);
    io("frameUs", p.frameUs);
    io.group("motion", [&](IO& m) {
      m("ticks", p.motionTicks);
      m.floats("odometry", p.odometry.forward, p.odometry.left, p.odometry.turn);
      m("activeAction", p.activeAction);
    });
    io.group("kinematics", [&](IO& k) {
      k("support", p.kinematics.support);
      k("topCamera", p.kinematics.cameraToRobot[0]);
      k("bottomCamera", p.kinematics.cameraToRobot[1]);
    });
    io.map("detections", p.detections);
    io.map("localisation", p.localisation);
    io.map("action", p.action);
    io.map("game", p.game);
  }
};

template <>
struct Fields<gc::GameInfo> {  // the 1.0 keys first (state .. source), then 1.1's
  template <typename IO, typename G>
  static void visit(IO& io, G& g) {
    io.enumeration("state", g.state, 6);
    io.enumeration("phase", g.phase, 4);
    io.enumeration("setPlay", g.setPlay, 6);
    io.enumeration("kickoff", g.kickoff, 3);
    io("secsRemaining", g.secsRemaining);
    io("penalised", g.penalised);
    io("firstHalf", g.firstHalf);
    io("ourScore", g.ourScore);
    io("opponentScore", g.opponentScore);
    io.enumeration("source", g.source, 3);
    io("protocolVersion", g.protocolVersion);
    io("setPlayOurs", g.setPlayOurs);
    io("secondaryTime", g.secondaryTime);
    io("playersPerTeam", g.playersPerTeam);
    io("packetNumber", g.packetNumber);
    io("ourTeam", g.ourTeam);
    io("opponentTeam", g.opponentTeam);
    io.enumeration("ourColour", g.ourColour, 10);
    io.enumeration("opponentColour", g.opponentColour, 10);
    io.enumeration("ourGoalColour", g.ourGoalColour, 3);
    io("goalkeeper", g.goalkeeper);
    io("messageBudget", g.messageBudget);
    io("penalty", g.penalty);
    io("secsTillUnpenalised", g.secsTillUnpenalised);
    io("manualRequestPending", g.manualRequestPending);
    io("manualRequestPenalise", g.manualRequestPenalise);
    io("gameControllerAddress", g.gameControllerAddress);
    io("lastPacketUs", g.lastPacketUs);
    io("accepted", g.accepted);
    io("dropped", g.dropped);
    io("returnsSent", g.returnsSent);
  }
};

template <>
struct Fields<teamcomm::TeamPacket> {  // transmitter/TeamPacket.hpp's fields, as they arrived
  template <typename IO, typename T>
  static void visit(IO& io, T& p) {
    io("team", p.team);
    io("player", p.player);
    io("flags", p.flags);
    io("seq", p.sequence);
    io("uptimeMs", p.uptimeMs);
    io("pose", p.pose);
    io("poseVar", p.poseVar);
    io("ball", p.ball);
    io("ballVar", p.ballVar);
    io("ballRr", p.ballRr);
    io("ballRrVar", p.ballRrVar);
    io("ballAgeMs", p.ballAgeMs);
    io("action", p.action);
  }
};

template <>
struct Fields<teamcomm::Teammate> {
  template <typename IO, typename M>
  static void visit(IO& io, M& m) {
    io("present", m.present);
    io.map("packet", m.packet);
    io("receivedUs", m.receivedUs);
    io("sentUs", m.sentUs);
    io("accepted", m.accepted);
    io("lost", m.lost);
    io("duplicates", m.duplicates);
    io("old", m.old);
    io("late", m.late);
  }
};

}  // namespace

json header(const std::string& robot, const std::string& note) {
  return {{"type", "header"}, {"format", kFormatName}, {"major", kMajorVersion}, {"minor", kMinorVersion},
          {"created", static_cast<std::int64_t>(std::time(nullptr))}, {"robot", robot}, {"note", note}};
}

json encode(const SensorValues& s) { return encodeFields(s); }

json encode(const gc::GameInfo& g) { return encodeFields(g); }
void decode(const json& j, gc::GameInfo& g) { decodeFields(j, g); }

// {"accepted", "dropped": [per Rejection], "mates": [{"number": player, ...Teammate}]}: only the
// players ever heard, so a record of a lone robot carries a few bytes, not 20 empty entries.
json encode(const teamcomm::TeamData& t) {
  json mates = json::array();
  for (std::size_t n = 1; n < t.mates.size(); ++n) {
    if (t.mates[n].accepted == 0 && !t.mates[n].present) continue;
    json m = encodeFields(t.mates[n]);
    m["number"] = n;
    mates.push_back(std::move(m));
  }
  return {{"accepted", t.accepted}, {"dropped", array(t.dropped)}, {"mates", std::move(mates)}};
}
void decode(const json& j, teamcomm::TeamData& t) {
  if (!j.is_object()) bad("team", "a map");
  get(j, "accepted", t.accepted);
  getArray(j, "dropped", t.dropped);
  const auto it = j.find("mates");
  if (it == j.end() || it->is_null()) return;
  if (!it->is_array()) bad("mates", "an array");
  for (const json& m : *it) {
    if (!m.is_object()) bad("mates", "an array of maps");
    std::size_t n = 0;
    get(m, "number", n);
    if (n < 1 || n >= t.mates.size())
      throw FieldError("field 'number' is " + std::to_string(n) + ", not a player number 1.." +
                       std::to_string(t.mates.size() - 1));
    teamcomm::Teammate mate;
    decodeFields(m, mate);
    t.mates[n] = mate;
  }
}
void decode(const json& j, SensorValues& s) { decodeFields(j, s); }

json encode(const TouchFrame& f) {
  json j = encodeFields(f);
  j["type"] = "sensors";
  return j;
}
TouchFrame decodeSensors(const json& j) {
  TouchFrame f;
  decodeFields(j, f);
  return f;
}

json encode(const vision::CameraFrame& f) {
  const std::size_t n = f.yuyv ? static_cast<std::size_t>(f.width) * static_cast<std::size_t>(f.height) * 2 : 0;
  return {{"type", "camera"}, {"us", f.timestampUs}, {"camera", static_cast<int>(f.which)},
          {"width", f.width}, {"height", f.height},
          {"yuyv", json::binary(std::vector<std::uint8_t>(f.yuyv, f.yuyv + n))}};
}
namespace {
CameraRecord decodeCameraFrom(const json& j, std::vector<std::uint8_t>* pixels) {
  CameraRecord c;
  get(j, "us", c.timestampUs);
  getEnum(j, "camera", c.which, 2);
  get(j, "width", c.width);
  get(j, "height", c.height);
  const auto it = j.find("yuyv");
  if (it == j.end() || !it->is_binary()) bad("yuyv", "binary pixels");
  if (pixels)
    c.yuyv = std::move(*pixels);
  else
    c.yuyv = it->get_binary();
  if (c.width <= 0 || c.height <= 0 || c.width % 2 || c.width > kinematics::CameraIntrinsics::MAX_WIDTH ||
      c.height > 65535 ||
      c.yuyv.size() != static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height) * 2)
    throw FieldError("camera frame of " + std::to_string(c.width) + "x" + std::to_string(c.height) + " with " +
                     std::to_string(c.yuyv.size()) + " bytes of YUYV (needs even width, 2 bytes a pixel)");
  return c;
}
}  // namespace

CameraRecord decodeCamera(const json& j) { return decodeCameraFrom(j, nullptr); }

CameraRecord decodeCamera(json&& j) {
  const auto it = j.find("yuyv");
  return decodeCameraFrom(j, it != j.end() && it->is_binary() ? &it->get_binary() : nullptr);
}

json encode(const vision::VisionFrame& v) { return encodeFields(v); }
void decode(const json& j, vision::VisionFrame& v) { decodeFields(j, v); }

json encode(const loc::LocalisationState& l) { return encodeFields(l); }
void decode(const json& j, loc::LocalisationState& l) { decodeFields(j, l); }

json encode(const ActionCommand::All& a) { return encodeFields(a); }
void decode(const json& j, ActionCommand::All& a) { decodeFields(j, a); }

PerceptionRecord perceptionRecord(rstime::Microseconds timestampUs, const MotionBlackboard& motion,
                                  const PerceptionBlackboard& perception, bool newFrame, std::int64_t frameUs,
                                  const loc::LocalisationState& localisation, const ActionCommand::All& action,
                                  const gc::GameInfo& game, const teamcomm::TeamData& team, std::int64_t teamNowUs) {
  PerceptionRecord p;
  p.timestampUs = timestampUs;
  p.cycle = perception.cycles;
  p.newFrame = newFrame;
  p.frameUs = frameUs;
  p.motionTicks = motion.ticks;
  p.odometry = motion.odometry;
  p.activeAction = motion.activeAction;
  p.kinematics.support = static_cast<int>(perception.geometry.support);
  for (int c = 0; c < 2; ++c)
    p.kinematics.cameraToRobot[static_cast<std::size_t>(c)] =
        perception.geometry.camera[static_cast<std::size_t>(c)].cameraToRobot;
  p.detections = perception.vision;
  p.localisation = localisation;
  p.action = action;
  p.game = game;
  p.team = team;
  p.teamNowUs = teamNowUs;
  return p;
}

json encode(const PerceptionRecord& p) {
  json j = encodeFields(p);
  j["type"] = "perception";
  j["team"] = encode(p.team);
  j["team"]["nowUs"] = p.teamNowUs;
  return j;
}

PerceptionRecord decodePerception(const json& j) {
  PerceptionRecord p;
  decodeFields(j, p);
  if (const json* t = objectAt(j, "team")) {
    decode(*t, p.team);
    get(*t, "nowUs", p.teamNowUs);
  }
  return p;
}

}  // namespace recording
