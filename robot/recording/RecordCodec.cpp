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
const json* object(const json& j, const char* key) {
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

json ball(const loc::BallEstimate& b) {
  return {{"valid", b.valid}, {"x", b.x}, {"y", b.y}, {"vx", b.vx}, {"vy", b.vy}, {"var", array(b.var)},
          {"seenUs", b.seenUs}};
}
void ball(const json& j, const char* key, loc::BallEstimate& b) {
  const json* o = object(j, key);
  if (!o) return;
  get(*o, "valid", b.valid);
  get(*o, "x", b.x);
  get(*o, "y", b.y);
  get(*o, "vx", b.vx);
  get(*o, "vy", b.vy);
  getArray(*o, "var", b.var);
  get(*o, "seenUs", b.seenUs);
}

}  // namespace

json header(const std::string& robot, const std::string& note) {
  return {{"type", "header"}, {"format", kFormatName}, {"major", kMajorVersion}, {"minor", kMinorVersion},
          {"created", static_cast<std::int64_t>(std::time(nullptr))}, {"robot", robot}, {"note", note}};
}

json encode(const SensorValues& s) {
  return {{"joints", array(s.jointAngles)},       {"stiffness", array(s.jointStiffnesses)},
          {"temperature", array(s.jointTemperatures)}, {"current", array(s.jointCurrents)},
          {"sensors", array(s.sensors)},         {"sonar", array(s.sonar)}};
}
void decode(const json& j, SensorValues& s) {
  getArray(j, "joints", s.jointAngles);
  getArray(j, "stiffness", s.jointStiffnesses);
  getArray(j, "temperature", s.jointTemperatures);
  getArray(j, "current", s.jointCurrents);
  getArray(j, "sensors", s.sensors);
  getArray(j, "sonar", s.sonar);
}

json encode(const TouchFrame& f) {
  json j = encode(f.sensors);
  j["type"] = "sensors";
  j["us"] = f.timestamp;
  j["seq"] = f.sequence;
  j["missed"] = f.missedFrames;
  j["standing"] = f.standing;
  j["chestClicks"] = f.buttons.chestClicks;
  j["gestures"] = f.buttons.gestures;
  return j;
}
TouchFrame decodeSensors(const json& j) {
  TouchFrame f;
  decode(j, f.sensors);
  get(j, "us", f.timestamp);
  get(j, "seq", f.sequence);
  get(j, "missed", f.missedFrames);
  get(j, "standing", f.standing);
  get(j, "chestClicks", f.buttons.chestClicks);
  get(j, "gestures", f.buttons.gestures);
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

json encode(const vision::VisionFrame& v) {
  json j = {{"camera", static_cast<int>(v.camera)}, {"us", v.timestampUs}, {"ballSeen", v.ballSeen}};
  const vision::BallDetection& b = v.ball;
  j["ball"] = {{"u", b.centreU}, {"v", b.centreV}, {"r", b.radiusPx}, {"rr", rr(b.rr)}, {"rrValid", b.rrValid},
               {"radiusDistanceMm", b.radiusDistanceMm}, {"edgePoints", b.edgePoints}};
  json posts = json::array();
  for (int i = 0; i < v.numPosts && i < vision::VisionFrame::MAX_POSTS; ++i) {
    const vision::PostDetection& p = v.posts[static_cast<std::size_t>(i)];
    posts.push_back({{"colour", static_cast<int>(p.colour)}, {"side", static_cast<int>(p.side)}, {"box", box(p.box)},
                     {"bottomSeen", p.bottomSeen}, {"topSeen", p.topSeen},
                     {"distanceFromWidth", p.distanceFromWidth}, {"rr", rr(p.rr)}});
  }
  j["posts"] = std::move(posts);
  json edges = json::array();
  for (int i = 0; i < v.numEdges && i < vision::VisionFrame::MAX_EDGES; ++i) {
    const vision::FieldEdgeLine& e = v.edges[static_cast<std::size_t>(i)];
    edges.push_back({{"t", json::array({e.t1, e.t2, e.t3})}, {"inliers", e.inliers},
                     {"groundValid", e.groundValid}, {"rr", rr(e.rr)}});
  }
  j["edges"] = std::move(edges);
  json lines = json::array();
  for (int i = 0; i < v.numLinePoints && i < vision::VisionFrame::MAX_FIELD_LINE_POINTS; ++i) {
    const vision::FieldLinePoint& p = v.linePoints[static_cast<std::size_t>(i)];
    lines.push_back({{"u", p.u}, {"v", p.v}, {"rr", rr(p.rr)}});
  }
  j["linePoints"] = std::move(lines);
  json robots = json::array();
  for (int i = 0; i < v.numRobots && i < vision::VisionFrame::MAX_ROBOTS; ++i) {
    const vision::RobotDetection& r = v.robots[static_cast<std::size_t>(i)];
    robots.push_back({{"team", static_cast<int>(r.team)}, {"box", box(r.box)}, {"touchesBottom", r.touchesBottom},
                      {"rrValid", r.rrValid}, {"rr", rr(r.rr)}});
  }
  j["robots"] = std::move(robots);
  return j;
}

void decode(const json& j, vision::VisionFrame& v) {
  getEnum(j, "camera", v.camera, 2);
  get(j, "us", v.timestampUs);
  get(j, "ballSeen", v.ballSeen);
  if (const json* b = object(j, "ball")) {
    get(*b, "u", v.ball.centreU);
    get(*b, "v", v.ball.centreV);
    get(*b, "r", v.ball.radiusPx);
    rr(*b, "rr", v.ball.rr);
    get(*b, "rrValid", v.ball.rrValid);
    get(*b, "radiusDistanceMm", v.ball.radiusDistanceMm);
    get(*b, "edgePoints", v.ball.edgePoints);
  }
  list(j, "posts", v.posts, v.numPosts, [](const json& o, vision::PostDetection& p) {
    getEnum(o, "colour", p.colour, vision::NUM_COLOURS);
    getEnum(o, "side", p.side, 3);
    box(o, "box", p.box);
    get(o, "bottomSeen", p.bottomSeen);
    get(o, "topSeen", p.topSeen);
    get(o, "distanceFromWidth", p.distanceFromWidth);
    rr(o, "rr", p.rr);
  });
  list(j, "edges", v.edges, v.numEdges, [](const json& o, vision::FieldEdgeLine& e) {
    std::array<float, 3> t{e.t1, e.t2, e.t3};
    getArray(o, "t", t);
    e.t1 = t[0];
    e.t2 = t[1];
    e.t3 = t[2];
    get(o, "inliers", e.inliers);
    get(o, "groundValid", e.groundValid);
    rr(o, "rr", e.rr);
  });
  list(j, "linePoints", v.linePoints, v.numLinePoints, [](const json& o, vision::FieldLinePoint& p) {
    get(o, "u", p.u);
    get(o, "v", p.v);
    rr(o, "rr", p.rr);
  });
  list(j, "robots", v.robots, v.numRobots, [](const json& o, vision::RobotDetection& r) {
    getEnum(o, "team", r.team, vision::NUM_COLOURS);
    box(o, "box", r.box);
    get(o, "touchesBottom", r.touchesBottom);
    get(o, "rrValid", r.rrValid);
    rr(o, "rr", r.rr);
  });
}

json encode(const loc::LocalisationState& l) {
  json obstacles = json::array();
  for (int i = 0; i < l.numObstacles && i < loc::LocalisationState::MAX_OBSTACLES; ++i) {
    const loc::Obstacle& o = l.obstacles[static_cast<std::size_t>(i)];
    obstacles.push_back({{"x", o.x}, {"y", o.y}, {"var", o.var}, {"lostCount", o.lostCount},
                         {"seenCount", o.seenCount}, {"type", static_cast<int>(o.type)}, {"fromSonar", o.fromSonar}});
  }
  const loc::RobotRelativeBall& b = l.ballRr;
  return {{"pose", abs(l.pose)},
          {"mode", static_cast<int>(l.mode)},
          {"converged", l.converged},
          {"kidnapFactor", l.kidnapFactor},
          {"particles", l.particles},
          {"poseUs", l.poseUs},
          {"ballRr", {{"valid", b.valid}, {"x", b.x}, {"y", b.y}, {"vx", b.vx}, {"vy", b.vy},
                      {"framesSinceSeen", b.framesSinceSeen}, {"seenUs", b.seenUs}}},
          {"ballEgo", ball(l.ballEgo)},
          {"ballTeam", ball(l.ballTeam)},
          {"obstacles", std::move(obstacles)},
          {"updates", l.updates},
          {"outliers", l.outliers},
          {"rejectedInput", l.rejectedInput}};
}

void decode(const json& j, loc::LocalisationState& l) {
  abs(j, "pose", l.pose);
  getEnum(j, "mode", l.mode, 2);
  get(j, "converged", l.converged);
  get(j, "kidnapFactor", l.kidnapFactor);
  get(j, "particles", l.particles);
  get(j, "poseUs", l.poseUs);
  if (const json* b = object(j, "ballRr")) {
    get(*b, "valid", l.ballRr.valid);
    get(*b, "x", l.ballRr.x);
    get(*b, "y", l.ballRr.y);
    get(*b, "vx", l.ballRr.vx);
    get(*b, "vy", l.ballRr.vy);
    get(*b, "framesSinceSeen", l.ballRr.framesSinceSeen);
    get(*b, "seenUs", l.ballRr.seenUs);
  }
  ball(j, "ballEgo", l.ballEgo);
  ball(j, "ballTeam", l.ballTeam);
  list(j, "obstacles", l.obstacles, l.numObstacles, [](const json& o, loc::Obstacle& ob) {
    get(o, "x", ob.x);
    get(o, "y", ob.y);
    get(o, "var", ob.var);
    get(o, "lostCount", ob.lostCount);
    get(o, "seenCount", ob.seenCount);
    getEnum(o, "type", ob.type, 3);
    get(o, "fromSonar", ob.fromSonar);
  });
  get(j, "updates", l.updates);
  get(j, "outliers", l.outliers);
  get(j, "rejectedInput", l.rejectedInput);
}

json encode(const ActionCommand::All& a) {
  const ActionCommand::LED& l = a.leds;
  return {{"body", {{"actionType", static_cast<int>(a.body.actionType)}, {"forward", a.body.forward},
                    {"left", a.body.left}, {"turn", a.body.turn}, {"power", a.body.power}}},
          {"head", {{"yaw", a.head.yaw}, {"pitch", a.head.pitch}, {"yawSpeed", a.head.yawSpeed},
                    {"pitchSpeed", a.head.pitchSpeed}, {"isRelative", a.head.isRelative}}},
          {"leds", {{"leftEar", l.leftEar}, {"rightEar", l.rightEar}, {"leftEye", rgb(l.leftEye)},
                    {"rightEye", rgb(l.rightEye)}, {"chestButton", rgb(l.chestButton)},
                    {"leftFoot", rgb(l.leftFoot)}, {"rightFoot", rgb(l.rightFoot)}}}};
}

void decode(const json& j, ActionCommand::All& a) {
  if (const json* b = object(j, "body")) {
    getEnum(*b, "actionType", a.body.actionType, ActionCommand::Body::NUMBER_OF_ACTION_TYPES);
    get(*b, "forward", a.body.forward);
    get(*b, "left", a.body.left);
    get(*b, "turn", a.body.turn);
    get(*b, "power", a.body.power);
  }
  if (const json* h = object(j, "head")) {
    get(*h, "yaw", a.head.yaw);
    get(*h, "pitch", a.head.pitch);
    get(*h, "yawSpeed", a.head.yawSpeed);
    get(*h, "pitchSpeed", a.head.pitchSpeed);
    get(*h, "isRelative", a.head.isRelative);
  }
  if (const json* l = object(j, "leds")) {
    get(*l, "leftEar", a.leds.leftEar);
    get(*l, "rightEar", a.leds.rightEar);
    rgb(*l, "leftEye", a.leds.leftEye);
    rgb(*l, "rightEye", a.leds.rightEye);
    rgb(*l, "chestButton", a.leds.chestButton);
    rgb(*l, "leftFoot", a.leds.leftFoot);
    rgb(*l, "rightFoot", a.leds.rightFoot);
  }
}

PerceptionRecord perceptionRecord(rstime::Microseconds timestampUs, const MotionBlackboard& motion,
                                  const PerceptionBlackboard& perception, bool newFrame, std::int64_t frameUs,
                                  const loc::LocalisationState& localisation, const ActionCommand::All& action,
                                  const gc::GameInfo& game) {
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
  p.gameState = static_cast<int>(game.state);
  p.gamePhase = static_cast<int>(game.phase);
  p.setPlay = static_cast<int>(game.setPlay);
  p.kickoff = static_cast<int>(game.kickoff);
  p.secsRemaining = game.secsRemaining;
  p.penalised = game.penalised;
  p.firstHalf = game.firstHalf;
  p.ourScore = game.ourScore;
  p.opponentScore = game.opponentScore;
  p.gameSource = static_cast<int>(game.source);
  return p;
}

json encode(const PerceptionRecord& p) {
  return {{"type", "perception"},
          {"us", p.timestampUs},
          {"cycle", p.cycle},
          {"newFrame", p.newFrame},
          {"frameUs", p.frameUs},
          {"motion", {{"ticks", p.motionTicks},
                      {"odometry", json::array({p.odometry.forward, p.odometry.left, p.odometry.turn})},
                      {"activeAction", p.activeAction}}},
          {"kinematics", {{"support", p.kinematics.support},
                          {"topCamera", transform(p.kinematics.cameraToRobot[0])},
                          {"bottomCamera", transform(p.kinematics.cameraToRobot[1])}}},
          {"detections", encode(p.detections)},
          {"localisation", encode(p.localisation)},
          {"action", encode(p.action)},
          {"game", {{"state", p.gameState}, {"phase", p.gamePhase}, {"setPlay", p.setPlay},
                    {"kickoff", p.kickoff}, {"secsRemaining", p.secsRemaining}, {"penalised", p.penalised},
                    {"firstHalf", p.firstHalf}, {"ourScore", p.ourScore}, {"opponentScore", p.opponentScore},
                    {"source", p.gameSource}}}};
}

PerceptionRecord decodePerception(const json& j) {
  PerceptionRecord p;
  get(j, "us", p.timestampUs);
  get(j, "cycle", p.cycle);
  get(j, "newFrame", p.newFrame);
  get(j, "frameUs", p.frameUs);
  if (const json* m = object(j, "motion")) {
    get(*m, "ticks", p.motionTicks);
    std::array<float, 3> o{p.odometry.forward, p.odometry.left, p.odometry.turn};
    getArray(*m, "odometry", o);
    p.odometry = {o[0], o[1], o[2]};
    get(*m, "activeAction", p.activeAction);
  }
  if (const json* k = object(j, "kinematics")) {
    get(*k, "support", p.kinematics.support);
    transform(*k, "topCamera", p.kinematics.cameraToRobot[0]);
    transform(*k, "bottomCamera", p.kinematics.cameraToRobot[1]);
  }
  if (const json* d = object(j, "detections")) decode(*d, p.detections);
  if (const json* l = object(j, "localisation")) decode(*l, p.localisation);
  if (const json* a = object(j, "action")) decode(*a, p.action);
  if (const json* g = object(j, "game")) {
    get(*g, "state", p.gameState);
    get(*g, "phase", p.gamePhase);
    get(*g, "setPlay", p.setPlay);
    get(*g, "kickoff", p.kickoff);
    get(*g, "secsRemaining", p.secsRemaining);
    get(*g, "penalised", p.penalised);
    get(*g, "firstHalf", p.firstHalf);
    get(*g, "ourScore", p.ourScore);
    get(*g, "opponentScore", p.opponentScore);
    get(*g, "source", p.gameSource);
  }
  return p;
}

}  // namespace recording
