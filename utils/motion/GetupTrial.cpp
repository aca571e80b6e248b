#include "GetupTrial.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <set>
#include <string>

#include "RobotXml.hpp"
#include "SimWorld.hpp"
#include "WorldSetup.hpp"
#include "motion/generator/ActionGenerator.hpp"
#include "motion/generator/ClippedGenerator.hpp"
#include "motion/generator/DistributedGenerator.hpp"
#include "motion/generator/FallGuardGenerator.hpp"
#include "motion/generator/Poses.hpp"
#include "motion/generator/StandGenerator.hpp"

namespace motiontools {

using Body = ActionCommand::Body;
namespace J = body::Joints;

GetupScripts loadGetupScripts(const std::string& posDir) {
  const std::filesystem::path d(posDir);
  return {loadPosFile((d / "getupFront.pos").string()), loadPosFile((d / "getupBack.pos").string())};
}

std::vector<TrialCondition> scenarioConditions(unsigned seed, int tries, bool front, bool sideways) {
  // The draws of GetupScenario.cpp, in its order: the sensor seed, then the push's x and y.
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<TrialCondition> out;
  for (int i = 0; i < tries; ++i) {
    TrialCondition c;
    c.sensorSeed = static_cast<unsigned>(rng());
    c.pushX = (front ? 1 : -1) * (4 + u(rng));
    c.pushY = u(rng);
    if (sideways) c = {c.sensorSeed, -c.pushY, c.pushX};
    out.push_back(c);
  }
  return out;
}

namespace {

struct P2 {
  double x, y;
};

double cross(const P2& o, const P2& a, const P2& b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

std::vector<P2> convexHull(std::vector<P2> p) {  // counter-clockwise, Andrew's monotone chain
  std::sort(p.begin(), p.end(), [](const P2& a, const P2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (p.size() < 3) return p;
  std::vector<P2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

double segmentDistance(const P2& p, const P2& a, const P2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0;
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

// Distance from p to the hull's boundary, positive inside; -1 m for no hull.
double signedDistance(const P2& p, const std::vector<P2>& h) {
  if (h.empty()) return -1;
  if (h.size() < 3) {
    double d = 1e9;
    for (std::size_t i = 0; i < h.size(); ++i) d = std::min(d, segmentDistance(p, h[i], h[(i + 1) % h.size()]));
    return -d;
  }
  bool inside = true;
  double d = 1e9;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const P2& a = h[i];
    const P2& b = h[(i + 1) % h.size()];
    if (cross(a, b, p) < 0) inside = false;
    d = std::min(d, segmentDistance(p, a, b));
  }
  return inside ? d : -d;
}

// The centre of mass against the hull of the soles' contacts with the carpet (m, + inside).
double feetMargin(const mjModel* m, const mjData* d, int torso, int lfoot, int rfoot) {
  std::vector<P2> feet;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int b1 = m->geom_bodyid[c.geom1], b2 = m->geom_bodyid[c.geom2];
    if (b1 != 0 && b2 != 0) continue;
    const int b = b1 == 0 ? b2 : b1;
    if (b == lfoot || b == rfoot) feet.push_back({c.pos[0], c.pos[1]});
  }
  const mjtNum* com = d->subtree_com + 3 * torso;
  return signedDistance({com[0], com[1]}, convexHull(feet));
}

int lying(const mjData* d, int torso) {
  const double xz = d->xmat[9 * torso + 6];  // world z of the torso's x axis
  return xz < -0.7 ? 1 : xz > 0.7 ? -1 : 0;
}

// One line per keyframe end: where the robot is and what holds it.
void describe(const mjModel* m, const mjData* d, int torso, int keyframe, double t) {
  const mjtNum* R = d->xmat + 9 * torso;
  const double pitch = std::asin(std::clamp(-R[6], -1.0, 1.0)) * 180 / M_PI;
  const double roll = std::atan2(R[7], R[8]) * 180 / M_PI;
  const mjtNum* com = d->subtree_com + 3 * torso;
  std::vector<P2> pts, feet;
  std::set<std::string> touching;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int b1 = m->geom_bodyid[c.geom1], b2 = m->geom_bodyid[c.geom2];
    if ((b1 == 0) == (b2 == 0)) continue;  // only against the world's geoms
    const char* n = mj_id2name(m, mjOBJ_BODY, b1 == 0 ? b2 : b1);
    std::string name = n ? n : "?";
    if (name.rfind("r0/", 0) != 0) continue;  // the ball on the carpet
    name = name.substr(3);
    touching.insert(name);
    pts.push_back({c.pos[0], c.pos[1]});
    if (name == "l_ankle" || name == "r_ankle") feet.push_back({c.pos[0], c.pos[1]});
  }
  const double margin = signedDistance({com[0], com[1]}, convexHull(pts));
  const double footMargin = signedDistance({com[0], com[1]}, convexHull(feet));
  std::string sat;
  for (std::size_t j = 0; j < J::NUM; ++j) {
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, (sim::robotPrefix(0) + std::string(J::names[j])).c_str());
    if (a < 0) continue;
    const double lim = m->actuator_forcerange[2 * a + 1];
    if (lim > 0 && std::fabs(d->actuator_force[a]) > 0.95 * lim) sat += " " + std::string(J::names[j]);
  }
  std::string on;
  for (const std::string& s : touching) on += (on.empty() ? "" : ",") + s;
  // The measured angles that matter most (deg): left shoulder pitch, then the left leg.
  std::string angles;
  for (const char* jn : {"LShoulderPitch", "LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch",
                         "LAnkleRoll"}) {
    const int id = mj_name2id(m, mjOBJ_JOINT, (sim::robotPrefix(0) + jn).c_str());
    char b[16];
    std::snprintf(b, sizeof b, " %.0f", d->qpos[m->jnt_qposadr[id]] * 180 / M_PI);
    angles += b;
  }
  on += " | SP HYP HR HP KP AP AR" + angles;
  std::printf("  kf %2d t %5.2f: torso %3.0f mm x-up %+.2f y-up %+.2f pitch %4.0f roll %4.0f | CoM z %3.0f, %+4.0f mm in hull, %+5.0f in feet's | on %s%s%s\n",
              keyframe, t, d->xpos[3 * torso + 2] * 1000, R[6], R[7], pitch, roll, com[2] * 1000, margin * 1000, footMargin * 1000,
              on.empty() ? "-" : on.c_str(), sat.empty() ? "" : " | at torque limit:", sat.c_str());
}

}  // namespace

TrialResult runGetupTrial(const GetupScripts& scripts, const TrialCondition& c, const TrialOptions& o) {
  sim::SimConfig config = o.config ? *o.config : sim::loadSimulatorConfig(sim::defaultConfigPath());
  config.sensors.seed = c.sensorSeed;
  if (o.sensorNoise) {
    config.sensors.accelNoise = std::max(config.sensors.accelNoise, 0.01f);
    config.sensors.gyroNoise = std::max(config.sensors.gyroNoise, 0.05f);
    config.sensors.fsrNoise = std::max(config.sensors.fsrNoise, 0.2f);
  }
  sim::RobotSetup r;
  r.variationSeed = o.robotSeed;
  r.pose.angles = poses::stand();
  r.pose.stiffnesses.fill(1.0f);
  sim::SimWorld w(config, {r});
  w.placeBall(3500, 2500);  // a corner of the carpet, out of the way

  // The Motion thread's tree for these actions (makeStandardGenerators without the walks).
  auto dist = std::make_unique<DistributedGenerator>();
  dist->set(Body::STAND, std::make_shared<StandGenerator>(500.0f, 0.5f, 1.0f));
  const auto frontGen = std::make_shared<ActionGenerator>("getupFront.pos", scripts.front);
  const auto backGen = std::make_shared<ActionGenerator>("getupBack.pos", scripts.back);
  dist->set(Body::GETUP_FRONT, frontGen, true);
  dist->set(Body::GETUP_BACK, backGen, true);
  auto guardOwner = std::make_unique<FallGuardGenerator>(std::move(dist));
  FallGuardGenerator* guard = guardOwner.get();
  ClippedGenerator tree(std::move(guardOwner));

  ActionCommand::All stand;
  stand.body.actionType = Body::STAND;
  const mjModel* m = w.model();
  const mjData* d = w.data();
  const int torso = mj_name2id(m, mjOBJ_BODY, (sim::robotPrefix(0) + "torso").c_str());
  const int lfoot = mj_name2id(m, mjOBJ_BODY, (sim::robotPrefix(0) + "l_ankle").c_str());
  const int rfoot = mj_name2id(m, mjOBJ_BODY, (sim::robotPrefix(0) + "r_ankle").c_str());
  auto tick = [&] {
    Odometry odo;
    w.command(0, tree.makeJoints(stand, w.sensors(0), odo));
    w.step10ms();
  };
  for (int k = 0; k < 100; ++k) tick();
  w.push(0, {c.pushX, c.pushY, 0}, 0.1);
  const long t0 = static_cast<long>(w.cycle());

  TrialResult res;
  const long need = std::lround((o.standFor + o.stableFor) * 100);
  const long timeout = std::lround(o.timeout * 100);
  long upFor = 0, upSince = -1;
  bool wasDown = false;
  // The running script: its generator tells which keyframe it plays (holds make the ends
  // depend on the joints, not only on the durations).
  const ActionGenerator* playing = nullptr;
  std::size_t lastKeyframe = 0;
  std::uint64_t getups = 0;
  // The search's partial credit: the best half second of height times uprightness.
  constexpr int WINDOW = 50;
  std::array<double, WINDOW> q{};
  double best = 0;
  long sinceGetup = 0;
  double prone = 0;  // how far the torso got onto its front once a get-up ran (a back get-up may roll)
  for (long n = 0; n < timeout; ++n) {
    tick();
    const long now = static_cast<long>(w.cycle()) - t0;
    if (guard->getups() != getups) {
      getups = guard->getups();
      res.getups = static_cast<int>(getups);
      const bool front = guard->overriding() == Body::GETUP_FRONT;
      playing = front ? frontGen.get() : backGen.get();
      lastKeyframe = playing->keyframe();
      if (o.verbose) std::printf("  t %5.2f: %s started\n", now / 100.0, front ? "GETUP_FRONT" : "GETUP_BACK");
    }
    if (o.verbose && playing && playing->keyframe() != lastKeyframe) {
      describe(m, d, torso, static_cast<int>(playing->keyframe()), now / 100.0);
      lastKeyframe = playing->keyframe();
      if (!playing->isActive()) playing = nullptr;
    }
    const bool fallen = w.fallen(0);
    const double z = w.torsoHeight(0);
    if (!wasDown && fallen && now > 100) {
      wasDown = true;
      res.landed = lying(d, torso);
      if (o.onlySide != 0 && res.landed != o.onlySide) return res;
    }
    // Height and uprightness, and (half as much) the centre of mass coming over the feet.
    const double up = std::clamp(d->xmat[9 * torso + 8], 0.0, 1.0) * std::min(z / 0.30, 1.0) +
                      0.5 * std::clamp((feetMargin(m, d, torso, lfoot, rfoot) + 0.3) / 0.3, 0.0, 1.0);
    // Only once a get-up has run: the half second after the push, before the robot is down,
    // would otherwise score as well as standing up (and did, capping the search at 2).
    if (getups > 0) {
      q[static_cast<std::size_t>(sinceGetup % WINDOW)] = up;
      prone = std::max(prone, (1 - d->xmat[9 * torso + 6]) / 2);  // 0 on the back, 1 on the front
      if (++sinceGetup >= WINDOW) best = std::max(best, *std::min_element(q.begin(), q.end()));
    }
    if (wasDown && !fallen && z > 0.25) {
      if (upFor++ == 0) upSince = now;
      if (upFor >= need) {
        res.stood = true;
        res.tUp = upSince / 100.0;
        break;
      }
    } else {
      upFor = 0;
    }
  }
  res.score = res.stood ? 10 - res.tUp / 10 : best + 0.5 * prone;  // <= 2
  if (o.verbose) {
    std::printf("  end t %5.2f: ", (static_cast<long>(w.cycle()) - t0) / 100.0);
    describe(m, d, torso, 0, (static_cast<long>(w.cycle()) - t0) / 100.0);
  }
  return res;
}

StaticPose staticPose(const mjModel* m, mjData* d, const std::array<float, J::NUM>& angles) {
  const std::string pre = sim::robotPrefix(0);
  auto jointQpos = [&](const std::string& n) {
    const int id = mj_name2id(m, mjOBJ_JOINT, (pre + n).c_str());
    if (id < 0) throw std::runtime_error("getup: the model has no joint " + n);
    return m->jnt_qposadr[id];
  };
  const int torso = mj_name2id(m, mjOBJ_BODY, (pre + "torso").c_str());
  const int root = m->jnt_qposadr[m->body_jntadr[torso]];
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = m->qpos0[i];
  d->qpos[root + 0] = d->qpos[root + 1] = 0;
  d->qpos[root + 2] = 1;
  d->qpos[root + 3] = 1;
  d->qpos[root + 4] = d->qpos[root + 5] = d->qpos[root + 6] = 0;
  for (std::size_t j = 0; j < J::NUM; ++j) d->qpos[jointQpos(std::string(J::names[j]))] = angles[j];
  d->qpos[jointQpos(sim::robotnames::COUPLED_HIP)] = angles[J::LHipYawPitch];
  mj_kinematics(m, d);
  mj_comPos(m, d);
  // The two soles' normals averaged point straight up (a symmetric pose stands with no roll);
  // Q is the smallest rotation that does that. World' = Q p, the lowest sole corner at z = 0.
  const int gl = mj_name2id(m, mjOBJ_GEOM, (pre + "LFoot").c_str());
  const int gr = mj_name2id(m, mjOBJ_GEOM, (pre + "RFoot").c_str());
  const mjtNum* RL = d->geom_xmat + 9 * gl;
  const mjtNum* RR = d->geom_xmat + 9 * gr;
  double n[3] = {RL[2] + RR[2], RL[5] + RR[5], RL[8] + RR[8]};
  const double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (double& v : n) v /= nn;
  // Rodrigues: rotate n onto z about k = n x z.
  const double k[3] = {n[1], -n[0], 0};
  const double sinA = std::hypot(k[0], k[1]), cosA = n[2];
  double Q[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  if (sinA > 1e-9) {
    const double u[3] = {k[0] / sinA, k[1] / sinA, 0};
    const double K[9] = {0, -u[2], u[1], u[2], 0, -u[0], -u[1], u[0], 0};
    double K2[9];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) K2[3 * i + j] = K[3 * i] * K[j] + K[3 * i + 1] * K[3 + j] + K[3 * i + 2] * K[6 + j];
    for (int i = 0; i < 9; ++i) Q[i] += sinA * K[i] + (1 - cosA) * K2[i];
  }
  auto rot = [&](const double* v) {
    return std::array<double, 3>{Q[0] * v[0] + Q[1] * v[1] + Q[2] * v[2], Q[3] * v[0] + Q[4] * v[1] + Q[5] * v[2],
                                 Q[6] * v[0] + Q[7] * v[1] + Q[8] * v[2]};
  };
  StaticPose out;
  std::vector<std::array<double, 3>> corners;
  for (int g : {gl, gr}) {
    const mjtNum* R = d->geom_xmat + 9 * g;
    const mjtNum* sz = m->geom_size + 3 * g;
    for (int sx : {-1, 1})
      for (int sy : {-1, 1}) {
        const double local[3] = {sx * sz[0], sy * sz[1], -sz[2]};
        double p[3];
        for (int i = 0; i < 3; ++i)
          p[i] = d->geom_xpos[3 * g + i] + R[3 * i] * local[0] + R[3 * i + 1] * local[1] + R[3 * i + 2] * local[2];
        corners.push_back(rot(p));
      }
  }
  double lowest = 1e9;
  for (const auto& c : corners) lowest = std::min(lowest, c[2]);
  const double zl[3] = {RL[2], RL[5], RL[8]};
  out.rightSoleTiltDeg = std::acos(std::clamp(rot(zl)[2], -1.0, 1.0)) * 180 / M_PI;  // both tilt alike
  double dz = 0;
  for (int i = 0; i < 4; ++i) dz += (corners[4 + i][2] - corners[i][2]) / 4;
  out.rightSoleDz = dz;
  const double* tp = d->xpos + 3 * torso;
  out.torsoZ = rot(tp)[2] - lowest;
  const double ex[3] = {1, 0, 0}, ey[3] = {0, 1, 0}, ez[3] = {0, 0, 1};
  const std::array<double, 3> X = rot(ex), Y = rot(ey), Z = rot(ez);
  out.pitchDeg = std::asin(std::clamp(-X[2], -1.0, 1.0)) * 180 / M_PI;
  out.rollDeg = std::atan2(Y[2], Z[2]) * 180 / M_PI;
  const std::array<double, 3> com = rot(d->subtree_com + 3 * torso);
  out.comZ = com[2] - lowest;
  std::vector<P2> pts;
  P2 c{0, 0};
  for (const auto& q : corners) {
    pts.push_back({q[0], q[1]});
    c.x += q[0] / 8, c.y += q[1] / 8;
  }
  out.comMargin = signedDistance({com[0], com[1]}, convexHull(pts));
  const double hn = std::hypot(X[0], X[1]);
  if (hn > 1e-6) out.comAheadOfCentre = ((com[0] - c.x) * X[0] + (com[1] - c.y) * X[1]) / hn;
  // The hands: the end of the wrist capsule (RobotXml's shape), less its radius.
  out.handZ = 1e9;
  for (const char* b : {"l_wrist", "r_wrist"}) {
    const int id = mj_name2id(m, mjOBJ_BODY, (pre + b).c_str());
    if (id < 0) continue;
    const mjtNum* R = d->xmat + 9 * id;
    const double local[3] = {0.055, 0, -0.005};
    double p[3];
    for (int i = 0; i < 3; ++i) p[i] = d->xpos[3 * id + i] + R[3 * i] * local[0] + R[3 * i + 1] * local[1] + R[3 * i + 2] * local[2];
    const std::array<double, 3> w = rot(p);
    if (w[2] - lowest - 0.022 < out.handZ) {
      out.handZ = w[2] - lowest - 0.022;
      out.handAhead = hn > 1e-6 ? ((w[0] - com[0]) * X[0] + (w[1] - com[1]) * X[1]) / hn : 0;
    }
  }
  const int sh = mj_name2id(m, mjOBJ_BODY, (pre + "LShoulder").c_str());
  if (sh >= 0) out.shoulderZ = rot(d->xpos + 3 * sh)[2] - lowest;
  const int kl = mj_name2id(m, mjOBJ_BODY, (pre + "LTibia").c_str()), kr = mj_name2id(m, mjOBJ_BODY, (pre + "RTibia").c_str());
  if (kl >= 0 && kr >= 0) {
    const mjtNum* a = d->xpos + 3 * kl;
    const mjtNum* b = d->xpos + 3 * kr;
    out.kneeGap = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
  }
  return out;
}

}  // namespace motiontools
