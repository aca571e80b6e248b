#include "SimWorld.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <random>
#include <stdexcept>

#include "CameraRenderer.hpp"
#include "FootSensors.hpp"
#include "MotorModel.hpp"
#include "SonarRays.hpp"
#include "Urdf.hpp"
#include "WorldXml.hpp"
#include "types/Coords.hpp"

namespace sim {

namespace J = body::Joints;
namespace S = body::Sensors;

namespace {

constexpr int BUTTONS = 5;
constexpr S::SensorCode BUTTON_SENSOR[BUTTONS] = {S::ChestBoardButton, S::LFootBumperLeft, S::LFootBumperRight,
                                                  S::RFootBumperLeft, S::RFootBumperRight};
constexpr double FALLEN_TILT = 50 * M_PI / 180;  // rad from vertical
constexpr double FALLEN_HEIGHT = 0.15;           // m of torso height
// Sonar hears goals, robots and the ball, not the carpet or its paint (geom groups, MjcfText.hpp).
constexpr std::array<mjtByte, mjNGROUP> SONAR_GROUPS = {1, 0, 1, 1, 0, 0};

}  // namespace

JointValues standPose(float stiffness) {
  using units::deg2rad;
  JointValues v;
  v.angles[J::LHipPitch] = v.angles[J::RHipPitch] = deg2rad(-30);
  v.angles[J::LKneePitch] = v.angles[J::RKneePitch] = deg2rad(60);
  v.angles[J::LAnklePitch] = v.angles[J::RAnklePitch] = deg2rad(-30);
  v.angles[J::LShoulderPitch] = v.angles[J::RShoulderPitch] = deg2rad(90);
  v.angles[J::LShoulderRoll] = deg2rad(8);
  v.angles[J::RShoulderRoll] = deg2rad(-8);
  v.angles[J::LElbowYaw] = deg2rad(-90);
  v.angles[J::RElbowYaw] = deg2rad(90);
  v.angles[J::LElbowRoll] = deg2rad(-30);
  v.angles[J::RElbowRoll] = deg2rad(30);
  v.stiffnesses.fill(stiffness);
  return v;
}

struct SimWorld::Robot {
  int index = 0;
  Team team = Team::Red;
  int torso = -1, leftFoot = -1, rightFoot = -1;  // body ids
  int rootQpos = -1, rootDof = -1;
  std::array<int, J::NUM> qpos{}, dof{}, actuator{};
  int coupledQpos = -1, coupledDof = -1;
  std::array<double, J::NUM> kp{}, kd{}, effort{}, maxVelocity{}, lower{}, upper{};
  std::array<double, J::NUM> target{}, setpoint{}, stiffness{}, torqueSum{}, current{};
  std::array<double, J::NUM> torqueLimit{};  // N m now: stiffness and temperature (applyStiffness)
  // Issue 16. Commands on their way to the motors (command latency), and timed targets.
  struct Pending {
    std::int64_t arriveUs;  // world time at which it acts
    JointValues joints;
    std::int64_t reachUs;   // world time its angles are reached
  };
  std::deque<Pending> pending;
  std::array<double, J::NUM> rampFrom{}, rampTo{};
  std::array<std::int64_t, J::NUM> rampStartUs{}, rampEndUs{};  // end <= start: no ramp
  // Sensor samples on their way back (sensor latency): front() is what is read, back() the newest.
  std::deque<SensorValues> history;
  // What sensors() returns: a copy of history.front(), at a fixed address, so a reference a
  // caller keeps across cycles stays valid and shows the newest reading (as before issue 16).
  SensorValues reading{};
  RobotVariation variation;
  std::mt19937 sensorRng;  // this robot's own draws (encoder noise, gyro drift)
  std::array<double, 2> gyroDrift{};  // rad/s, the bias's random walk so far
  std::array<double, 2> angle{};      // rad, the IMU filter's roll and pitch
  bool angleStarted = false;
  std::vector<ThermalModel> thermal;
  BatteryModel battery;
  int accAdr = -1, gyroAdr = -1, imuSite = -1;
  int sonarSite[2] = {-1, -1}, soleSite[2] = {-1, -1};
  int camera[2] = {-1, -1};  // Top, Bottom
  int footGeom[2] = {-1, -1};
  FsrLayout fsr[2];
  SensorValues sensors{};
  std::array<double, S::NUM> fsrAccum{};
  bool buttons[BUTTONS] = {};
  double releaseAt[BUTTONS] = {-1, -1, -1, -1, -1};  // s of sim time, -1: held until released
  bool sonarFailed = false;
  std::array<float, body::Sonar::NUM> sonar{};
  Vec3 pushForce{0, 0, 0};
  double pushUntil = -1;  // s
  double mass = 0;
  bool held = false;          // liftRobot(): the torso held in the air, as a referee's hands
  mjtNum heldRoot[7] = {};    // the free joint's pose while held

  explicit Robot(const SimConfig& c) : battery(c.power) {}
};

int SimWorld::siteId(const std::string& name) const {
  const int id = mj_name2id(m_, mjOBJ_SITE, name.c_str());
  if (id < 0) throw std::runtime_error("simulator model: no site '" + name + "'");
  return id;
}

int SimWorld::bodyId(const std::string& name) const {
  const int id = mj_name2id(m_, mjOBJ_BODY, name.c_str());
  if (id < 0) throw std::runtime_error("simulator model: no body '" + name + "'");
  return id;
}

SimWorld::SimWorld(const SimConfig& config, const std::vector<RobotSetup>& setups)
    : config_(config), rng_(config.sensors.seed) {
  validate(config_, "simulator config");
  if (config_.robot.urdf.empty()) config_.robot.urdf = defaultModelPath();
  const UrdfRobot nao = loadUrdf(config_.robot.urdf);
  std::vector<Team> teams;
  for (const RobotSetup& s : setups) teams.push_back(s.team);
  xml_ = worldXml(config_, nao, teams);

  // Load the generated MJCF from memory through MuJoCo's virtual file system.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "runswift_world.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml_.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot allocate the model in its virtual file system");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml_.data(), xml_.size());
  char error[1024] = {};
  m_ = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m_) throw std::runtime_error(std::string("MuJoCo rejected the generated world model: ") + error);
  d_ = mj_makeData(m_);

  ballBody_ = bodyId("ball");
  ballQpos_ = m_->jnt_qposadr[m_->body_jntadr[ballBody_]];
  ballDof_ = m_->jnt_dofadr[m_->body_jntadr[ballBody_]];

  for (std::size_t i = 0; i < setups.size(); ++i) {
    auto r = std::make_unique<Robot>(config_);
    r->index = static_cast<int>(i);
    r->team = setups[i].team;
    const std::string p = robotPrefix(r->index);
    r->torso = bodyId(p + robotnames::TORSO);
    r->leftFoot = bodyId(p + robotnames::LEFT_FOOT_BODY);
    r->rightFoot = bodyId(p + robotnames::RIGHT_FOOT_BODY);
    r->rootQpos = m_->jnt_qposadr[m_->body_jntadr[r->torso]];
    r->rootDof = m_->jnt_dofadr[m_->body_jntadr[r->torso]];
    for (std::size_t j = 0; j < J::NUM; ++j) {
      const std::string jn = p + std::string(J::names[j]);
      const int jid = mj_name2id(m_, mjOBJ_JOINT, jn.c_str());
      const int aid = mj_name2id(m_, mjOBJ_ACTUATOR, jn.c_str());
      if (jid < 0 || aid < 0) throw std::runtime_error("simulator model: no joint or actuator '" + jn + "'");
      const UrdfJoint& u = *nao.joint(std::string(J::names[j]));
      r->qpos[j] = m_->jnt_qposadr[jid];
      r->dof[j] = m_->jnt_dofadr[jid];
      r->actuator[j] = aid;
      r->kp[j] = servoKp(config_.motor, u.effort);
      r->kd[j] = r->kp[j] * config_.motor.dampingRatio;
      r->effort[j] = u.effort;
      r->maxVelocity[j] = u.velocity;
      r->lower[j] = u.lower;
      r->upper[j] = u.upper;
      r->thermal.emplace_back(config_.motor);
    }
    const int coupled = mj_name2id(m_, mjOBJ_JOINT, (p + robotnames::COUPLED_HIP).c_str());
    if (coupled < 0) throw std::runtime_error("simulator model: no joint " + p + robotnames::COUPLED_HIP);
    r->coupledQpos = m_->jnt_qposadr[coupled];
    r->coupledDof = m_->jnt_dofadr[coupled];
    const int acc = mj_name2id(m_, mjOBJ_SENSOR, (p + robotnames::ACCELEROMETER).c_str());
    const int gyro = mj_name2id(m_, mjOBJ_SENSOR, (p + robotnames::GYROMETER).c_str());
    if (acc < 0 || gyro < 0) throw std::runtime_error("simulator model: no IMU sensors for " + p);
    r->accAdr = m_->sensor_adr[acc];
    r->gyroAdr = m_->sensor_adr[gyro];
    r->imuSite = siteId(p + robotnames::ACCELEROMETER_SITE);
    r->sonarSite[0] = siteId(p + robotnames::LEFT_SONAR_SITE);
    r->sonarSite[1] = siteId(p + robotnames::RIGHT_SONAR_SITE);
    r->soleSite[0] = siteId(p + robotnames::LEFT_SOLE_SITE);
    r->soleSite[1] = siteId(p + robotnames::RIGHT_SOLE_SITE);
    r->camera[0] = mj_name2id(m_, mjOBJ_CAMERA, (p + robotnames::CAMERA_TOP).c_str());
    r->camera[1] = mj_name2id(m_, mjOBJ_CAMERA, (p + robotnames::CAMERA_BOTTOM).c_str());
    r->footGeom[0] = mj_name2id(m_, mjOBJ_GEOM, (p + robotnames::LEFT_FOOT_GEOM).c_str());
    r->footGeom[1] = mj_name2id(m_, mjOBJ_GEOM, (p + robotnames::RIGHT_FOOT_GEOM).c_str());
    if (r->camera[0] < 0 || r->camera[1] < 0 || r->footGeom[0] < 0 || r->footGeom[1] < 0)
      throw std::runtime_error("simulator model: no cameras or feet for " + p);
    // The FSR pads in the foot frame (their sites live on the ankle body).
    for (int side = 0; side < 2; ++side) {
      const char* const* names = side == 0 ? robotnames::LEFT_FSR_SITES : robotnames::RIGHT_FSR_SITES;
      double pos[4][2];
      for (int k = 0; k < 4; ++k) {
        const int s = siteId(p + names[k]);
        pos[k][0] = m_->site_pos[3 * s];
        pos[k][1] = m_->site_pos[3 * s + 1];
      }
      r->fsr[side] = {(pos[0][0] + pos[1][0]) / 2, (pos[2][0] + pos[3][0]) / 2, (pos[0][1] + pos[2][1]) / 2,
                      (pos[1][1] + pos[3][1]) / 2};
    }
    setupVariation(*r, setups[i].variationSeed ? setups[i].variationSeed : variationSeed(config_.variation, r->index));
    for (int b = 0; b < m_->nbody; ++b)
      if (m_->body_rootid[b] == r->torso) r->mass += m_->body_mass[b];
    robots_.push_back(std::move(r));
    // Limp until commanded, as a Nao whose DCM has not set any stiffness yet.
    for (std::size_t j = 0; j < J::NUM; ++j) applyStiffness(static_cast<int>(i), static_cast<int>(j));
  }
  // Issue 16: the carpet's friction and the feet's contact softness.
  const int carpet = mj_name2id(m_, mjOBJ_GEOM, "carpet");
  if (carpet < 0) throw std::runtime_error("simulator model: no geom 'carpet'");
  m_->geom_friction[3 * carpet] = config_.contact.carpetFriction;
  if (config_.contact.timeConstant > 0) {
    std::vector<int> soft = {carpet};
    for (const auto& r : robots_) soft.insert(soft.end(), {r->footGeom[0], r->footGeom[1]});
    for (int g : soft) {
      m_->geom_solref[mjNREF * g] = config_.contact.timeConstant;
      m_->geom_solref[mjNREF * g + 1] = config_.contact.dampingRatio;
    }
  }
  bool varied = false;
  for (const auto& r : robots_) varied |= r->variation.massScale != 1;
  if (varied) mj_setConst(m_, d_);  // the derived masses and inertias after the scaling
  sonarRays_ = std::make_unique<SonarRays>(m_, SONAR_GROUPS);
  geomRobot_.assign(m_->ngeom, -1);
  for (int g = 0; g < m_->ngeom; ++g) {
    const int root = m_->body_rootid[m_->geom_bodyid[g]];
    for (const auto& r : robots_)
      if (root == r->torso) geomRobot_[g] = r->index;
  }

  forward();
  placeBall(0, 0);
  for (std::size_t i = 0; i < setups.size(); ++i)
    placeRobot(static_cast<int>(i), setups[i].x, setups[i].y, setups[i].theta, setups[i].pose);
}

SimWorld::~SimWorld() {
  renderer_.reset();  // before the model it was built from
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

const SensorValues& SimWorld::sensors(int robot) const { return robots_.at(robot)->reading; }
const SensorValues& SimWorld::sensorsNow(int robot) const { return robots_.at(robot)->sensors; }
const RobotVariation& SimWorld::variation(int robot) const { return robots_.at(robot)->variation; }

void SimWorld::setupVariation(Robot& r, unsigned seed) {
  RobotVariation& v = r.variation;
  v.seed = seed;
  v.strength.fill(1.0);
  v.fsrGain.fill(1.0);
  v.footFriction = config_.robot.footFriction;
  std::normal_distribution<double> normal(0, 1);
  if (seed != 0) {
    // The robot: one seed, the same robot (issue 16).
    std::seed_seq seq{seed, 16u};
    std::mt19937 rng(seq);
    const VariationConfig& c = config_.variation;
    std::uniform_real_distribution<double> u(-1, 1);
    v.massScale = 1 + c.mass * u(rng);
    for (double& s : v.strength) s = 1 + c.strength * u(rng);
    v.footFriction = std::uniform_real_distribution<double>(c.frictionMin, c.frictionMax)(rng);
  }
  // Its sensors' biases: from its seed, else from the sensor seed and its index.
  std::seed_seq sseq{seed != 0 ? seed : config_.sensors.seed, seed != 0 ? 0u : static_cast<unsigned>(r.index + 1), 3u};
  r.sensorRng.seed(sseq);
  const SensorConfig& sc = config_.sensors;
  for (double& b : v.gyroBias) b = sc.gyroBias * normal(r.sensorRng);
  for (double& b : v.accelBias) b = sc.accelBias * normal(r.sensorRng);
  for (double& g : v.fsrGain) g = std::max(0.0, 1 + sc.fsrGain * normal(r.sensorRng));
  for (double& o : v.fsrOffset) o = sc.fsrOffset * normal(r.sensorRng);

  if (v.massScale != 1)
    for (int b = 0; b < m_->nbody; ++b)
      if (m_->body_rootid[b] == r.torso) {
        m_->body_mass[b] *= v.massScale;
        for (int k = 0; k < 3; ++k) m_->body_inertia[3 * b + k] *= v.massScale;
      }
  for (std::size_t j = 0; j < J::NUM; ++j) {
    r.effort[j] *= v.strength[j];
    r.kp[j] = servoKp(config_.motor, r.effort[j]);
    r.kd[j] = r.kp[j] * config_.motor.dampingRatio;
    // Gear friction (an estimate, SimConfig.hpp) on top of the model's own dry friction.
    if (config_.motor.gearFriction > 0)
      m_->dof_frictionloss[r.dof[j]] = config_.robot.frictionLoss + config_.motor.gearFriction * r.effort[j];
  }
  if (seed != 0)
    for (int g : r.footGeom) m_->geom_friction[3 * g] = v.footFriction;
}

void SimWorld::applyStiffness(int robot, int j) {
  Robot& r = *robots_[robot];
  const ServoGains g = scaledGains(r.kp[j], r.kd[j], r.effort[j], r.stiffness[j]);
  const int a = r.actuator[j];
  m_->actuator_gainprm[a * mjNGAIN] = g.kp;
  m_->actuator_biasprm[a * mjNBIAS + 1] = -g.kp;
  m_->actuator_biasprm[a * mjNBIAS + 2] = -g.kd;
  // A hot motor's current is limited (§3.1.1), whatever the stiffness asks.
  const double limit = g.maxTorque * thermalTorqueLimit(r.thermal[j].temperature(), config_.motor);
  m_->actuator_forcerange[2 * a] = -limit;
  m_->actuator_forcerange[2 * a + 1] = limit;
  r.torqueLimit[j] = limit;
}

void SimWorld::command(int robot, const JointValues& joints, std::optional<std::int64_t> reachUs) {
  Robot& r = *robots_.at(robot);
  const std::int64_t now = timeUs();
  const std::int64_t reach = reachUs.value_or(now);
  const std::int64_t delay = config_.latency.commandMs * 1000LL;
  if (delay == 0 && r.pending.empty()) {
    applyCommand(r, joints, reach);
    return;
  }
  // On its way to the motor boards: it acts `delay` later, and its timed target moves with it.
  r.pending.push_back({now + delay, joints, std::max(reach, now) + delay});
}

void SimWorld::applyCommand(Robot& r, const JointValues& joints, std::int64_t reachUs) {
  const std::int64_t now = timeUs();
  for (std::size_t j = 0; j < J::NUM; ++j) {
    const double a = joints.angles[j];
    if (std::isfinite(a)) {
      const double to = std::clamp(a, r.lower[j], r.upper[j]);
      if (reachUs > now) {
        // The DCM's interpolation: from where the target is now to `to` at reachUs.
        r.rampFrom[j] = r.target[j];
        r.rampTo[j] = to;
        r.rampStartUs[j] = now;
        r.rampEndUs[j] = reachUs;
      } else {
        r.target[j] = to;
        r.rampEndUs[j] = r.rampStartUs[j];
      }
    }
    const float s = joints.stiffnesses[j];
    if (s >= 0 && std::isfinite(s) && s != r.stiffness[j]) {
      r.stiffness[j] = std::min(1.0f, s);
      applyStiffness(r.index, static_cast<int>(j));
    }
  }
}

void SimWorld::step10ms() {
  const int n = config_.physics.substeps;
  const double dt = m_->opt.timestep;
  const MotorConfig& motor = config_.motor;
  for (auto& rp : robots_) {
    Robot& r = *rp;
    r.torqueSum.fill(0);
    // Commands whose latency has passed reach the motors now (issue 16).
    while (!r.pending.empty() && r.pending.front().arriveUs <= timeUs()) {
      const Robot::Pending p = r.pending.front();
      r.pending.pop_front();
      applyCommand(r, p.joints, p.reachUs);
    }
  }
  for (int k = 0; k < n; ++k) {
    const double tUs = static_cast<double>(timeUs()) + (k + 1) * dt * 1e6;  // this step's end
    for (auto& rp : robots_) {
      Robot& r = *rp;
      for (std::size_t j = 0; j < J::NUM; ++j) {
        if (r.rampEndUs[j] > r.rampStartUs[j]) {
          const double f = std::min(1.0, (tUs - static_cast<double>(r.rampStartUs[j])) /
                                             static_cast<double>(r.rampEndUs[j] - r.rampStartUs[j]));
          r.target[j] = r.rampFrom[j] + (r.rampTo[j] - r.rampFrom[j]) * f;
          if (f >= 1) r.rampEndUs[j] = r.rampStartUs[j];
        }
        r.setpoint[j] = motor.targetSlew ? slew(r.setpoint[j], r.target[j], r.maxVelocity[j], dt) : r.target[j];
        double ctrl = r.setpoint[j];
        if (motor.backlash > 0) {
          // The gears' play: the servo feels no error within it (a dead band, issue 16).
          const double q = d_->qpos[r.qpos[j]];
          ctrl = q + deadBand(r.setpoint[j] - q, motor.backlash);
        }
        d_->ctrl[r.actuator[j]] = ctrl;
        if (motor.torqueSpeed) {
          const TorqueRange t = torqueSpeedRange(r.torqueLimit[j], r.effort[j] * motor.stallTorqueFactor,
                                                   d_->qvel[r.dof[j]], r.maxVelocity[j]);
          m_->actuator_forcerange[2 * r.actuator[j]] = t.lower;
          m_->actuator_forcerange[2 * r.actuator[j] + 1] = t.upper;
        }
      }
      if (r.held) {
        for (int i = 0; i < 7; ++i) d_->qpos[r.rootQpos + i] = r.heldRoot[i];
        for (int i = 0; i < 6; ++i) d_->qvel[r.rootDof + i] = 0;
      }
      mjtNum* f = d_->xfrc_applied + 6 * r.torso;
      const bool pushing = d_->time < r.pushUntil;
      for (int i = 0; i < 3; ++i) f[i] = pushing ? r.pushForce[i] : 0;
    }
    const double stepStart = d_->time;  // a diverged step resets d_->time with the state
    bool anyHeld = false;
    for (const auto& r : robots_) anyHeld |= r->held;
    physicsStep(k == 0 && forwarded_ && !anyHeld);
    // MuJoCo quietly resets a diverged simulation to its initial state; a teleported robot
    // would poison every test, so divergence is an error here. (The caller prefixes
    // "simulator: ", so the message does not.)
    if (d_->warning[mjWARN_BADQACC].number > 0 || d_->warning[mjWARN_BADQPOS].number > 0 ||
        d_->warning[mjWARN_BADQVEL].number > 0)
      throw std::runtime_error("the physics diverged at t = " + std::to_string(stepStart + m_->opt.timestep) +
                               " s (lower physics.substeps' step or stiffen the model)");
    if (d_->warning[mjWARN_CNSTRFULL].number > 0 || d_->warning[mjWARN_CONTACTFULL].number > 0)
      throw std::runtime_error("the physics ran out of room at t = " + std::to_string(stepStart + m_->opt.timestep) +
                               " s: " + std::to_string(d_->nefc) + " constraint rows of " + std::to_string(m_->njmax) +
                               ", " + std::to_string(d_->ncon) + " contacts of " + std::to_string(m_->nconmax) +
                               " (WorldXml.hpp's maxConstraintRows / maxContacts)");
    for (auto& r : robots_)
      for (std::size_t j = 0; j < J::NUM; ++j) r->torqueSum[j] += std::fabs(d_->actuator_force[r->actuator[j]]);
  }
  ++cycle_;
  // mj_step leaves positions integrated past the forces and contacts it computed; one more
  // forward pass makes every sensor below read the same instant, the end of the cycle.
  forward();
  const double cycleS = 0.01;
  for (auto& rp : robots_) {
    Robot& r = *rp;
    for (int b = 0; b < BUTTONS; ++b)
      if (r.releaseAt[b] >= 0 && d_->time >= r.releaseAt[b]) r.buttons[b] = false, r.releaseAt[b] = -1;
    double total = 0;
    for (std::size_t j = 0; j < J::NUM; ++j) {
      r.current[j] = motorCurrent(r.torqueSum[j] / n, r.effort[j], config_.motor);
      r.thermal[j].step(r.current[j], cycleS);
      total += r.current[j];
      applyStiffness(r.index, static_cast<int>(j));  // the torque limit follows the temperature
    }
    r.battery.step(total, cycleS);
  }
  for (int i = 0; i < robotCount(); ++i) {
    if (cycle_ % 10 == 0) sampleSonar(i);  // §6.15: every 100 ms
    sampleSensors(i, true);
    publishSample(*robots_[i], true);
  }
  if (truthWriter_) truthWriter_->write(groundTruth());
}

void SimWorld::forward() {
  mj_forward(m_, d_);
  forwarded_ = true;
}

// mj_step with two savings (issue 15's match speed), the physics unchanged (PhysicsStepTest
// compares with plain mj_step: the state agrees to 1e-14, rounding):
// - no sensor stage: a cycle's sensors are read once, after its closing forward(), so computing
//   them in each of its steps was waste (the accelerometer alone costs a pass of
//   mj_rnePostConstraint over every body);
// - reuseForward: d_ holds a forward pass at this qpos and qvel (the previous cycle's closing
//   forward(), nothing moved since), so the position and velocity stages (kinematics, inertia,
//   collision, making the constraints) are not redone: only the controls, the applied forces and
//   the constraint solve change. (Not bit for bit: a forward pass writes its renormalised
//   free-joint quaternions back into qpos, so mj_step's extra pass moves the last bits.)
void SimWorld::physicsStep(bool reuseForward) {
  forwarded_ = false;
  if (m_->opt.integrator == mjINT_EULER) {
    mj_checkPos(m_, d_);
    mj_checkVel(m_, d_);
    mj_forwardSkip(m_, d_, reuseForward ? mjSTAGE_VEL : mjSTAGE_NONE, 1);
    mj_checkAcc(m_, d_);
    mj_Euler(m_, d_);
    return;
  }
  // MuJoCo 2.2's API has no mj_implicit of its own: the whole mj_step, its sensors switched off.
  m_->opt.disableflags |= mjDSBL_SENSOR;
  mj_step(m_, d_);
  m_->opt.disableflags &= ~mjDSBL_SENSOR;
}

void SimWorld::publishSample(Robot& r, bool newCycle) {
  if (newCycle || r.history.empty()) r.history.push_back(r.sensors);
  else r.history.back() = r.sensors;
  const std::size_t keep = static_cast<std::size_t>(config_.latency.sensorMs / 10) + 1;
  while (r.history.size() > keep) r.history.pop_front();
  r.reading = r.history.front();
}

void SimWorld::sampleSensors(int robot, bool newCycle) {
  Robot& r = *robots_[robot];
  const SensorConfig& sc = config_.sensors;
  SensorValues& s = r.sensors;
  std::mt19937& rng = rng_;
  auto noisy = [&](double v, float fraction) {
    if (fraction <= 0) return v;
    std::normal_distribution<double> n(1.0, fraction);
    return v * n(rng);
  };
  for (std::size_t j = 0; j < J::NUM; ++j) {
    s.jointAngles[j] = static_cast<float>(d_->qpos[r.qpos[j]]);
    s.jointStiffnesses[j] = static_cast<float>(r.stiffness[j]);
    s.jointTemperatures[j] = static_cast<float>(r.thermal[j].temperature());
    s.jointCurrents[j] = static_cast<float>(r.current[j]);
  }
  // The Nao reports the negated specific force (see SimWorld.hpp).
  const mjtNum* acc = d_->sensordata + r.accAdr;
  s.sensors[S::InertialAccX] = static_cast<float>(-noisy(acc[0], config_.sensors.accelNoise));
  s.sensors[S::InertialAccY] = static_cast<float>(-noisy(acc[1], config_.sensors.accelNoise));
  s.sensors[S::InertialAccZ] = static_cast<float>(-noisy(acc[2], config_.sensors.accelNoise));
  const mjtNum* gyr = d_->sensordata + r.gyroAdr;
  s.sensors[S::InertialGyrX] = static_cast<float>(noisy(gyr[0], config_.sensors.gyroNoise));
  s.sensors[S::InertialGyrY] = static_cast<float>(noisy(gyr[1], config_.sensors.gyroNoise));
  // Issue 16: the real sensors. Each joint's 12-bit encoder and its noise; the IMU's biases
  // (the gyro's drifting by a random walk each cycle).
  if (sc.jointEncoderBits > 0 || sc.jointNoise > 0) {
    std::normal_distribution<double> normal(0, 1);
    for (std::size_t j = 0; j < J::NUM; ++j) {
      double q = quantiseAngle(d_->qpos[r.qpos[j]], sc.jointEncoderBits);
      if (sc.jointNoise > 0) q += sc.jointNoise * normal(r.sensorRng);
      s.jointAngles[j] = static_cast<float>(q);
    }
  }
  if (newCycle && sc.gyroDrift > 0) {
    std::normal_distribution<double> normal(0, 1);
    for (double& g : r.gyroDrift) g += sc.gyroDrift * std::sqrt(0.01) * normal(r.sensorRng);
  }
  const RobotVariation& v = r.variation;
  s.sensors[S::InertialGyrX] += static_cast<float>(v.gyroBias[0] + r.gyroDrift[0]);
  s.sensors[S::InertialGyrY] += static_cast<float>(v.gyroBias[1] + r.gyroDrift[1]);
  s.sensors[S::InertialAccX] += static_cast<float>(v.accelBias[0]);
  s.sensors[S::InertialAccY] += static_cast<float>(v.accelBias[1]);
  s.sensors[S::InertialAccZ] += static_cast<float>(v.accelBias[2]);
  if (sc.angleFromFilter) {
    // The chest board's angles: the gyro integrated, pulled towards the accelerometer's
    // gravity direction with time constant angleFilterTime (a complementary filter), so they
    // lag and err while the torso accelerates, as the real ones do. The Nao's accelerometer
    // reads -g (R6, R7, R8) at rest (SimWorld.hpp), so roll = atan2(-AccY, -AccZ) and
    // pitch = atan2(AccX, hypot(AccY, AccZ)).
    const double ax = s.sensors[S::InertialAccX], ay = s.sensors[S::InertialAccY], az = s.sensors[S::InertialAccZ];
    const double accRoll = std::atan2(-ay, -az), accPitch = std::atan2(ax, std::hypot(ay, az));
    if (!newCycle || !r.angleStarted) {
      r.angle = {accRoll, accPitch};
      r.angleStarted = true;
    } else {
      const double dt = 0.01, k = std::min(1.0, dt / sc.angleFilterTime);
      r.angle[0] += s.sensors[S::InertialGyrX] * dt;
      r.angle[1] += s.sensors[S::InertialGyrY] * dt;
      r.angle[0] += k * std::remainder(accRoll - r.angle[0], 2 * M_PI);
      r.angle[1] += k * std::remainder(accPitch - r.angle[1], 2 * M_PI);
    }
    s.sensors[S::InertialAngleX] = static_cast<float>(r.angle[0]);
    s.sensors[S::InertialAngleY] = static_cast<float>(r.angle[1]);
  } else {
    // Torso roll and pitch from the IMU's orientation: Aldebaran's filter is exact at rest.
    const mjtNum* R = d_->site_xmat + 9 * r.imuSite;
    s.sensors[S::InertialAngleX] = static_cast<float>(std::atan2(R[7], R[8]));
    s.sensors[S::InertialAngleY] = static_cast<float>(std::atan2(-R[6], std::hypot(R[7], R[8])));
  }

  // FSRs (§6.14): each sole contact's force along the sole normal, shared among the pads.
  std::array<double, 8> fsr{};
  const double g = std::fabs(m_->opt.gravity[2]);
  for (int c = 0; c < d_->ncon; ++c) {
    const mjContact& con = d_->contact[c];
    for (int side = 0; side < 2; ++side) {
      if (con.geom1 != r.footGeom[side] && con.geom2 != r.footGeom[side]) continue;
      const int footBody = side == 0 ? r.leftFoot : r.rightFoot;
      const mjtNum* Rf = d_->xmat + 9 * footBody;
      const mjtNum* pf = d_->xpos + 3 * footBody;
      const Vec3 zFoot{Rf[2], Rf[5], Rf[8]};
      const Vec3 normal{con.frame[0], con.frame[1], con.frame[2]};
      const double along = std::fabs(dot(zFoot, normal));
      mjtNum f6[6];
      mj_contactForce(m_, d_, c, f6);
      // Local contact point: only the underside presses the pads.
      const Vec3 rel{con.pos[0] - pf[0], con.pos[1] - pf[1], con.pos[2] - pf[2]};
      const double lx = Rf[0] * rel[0] + Rf[3] * rel[1] + Rf[6] * rel[2];
      const double ly = Rf[1] * rel[0] + Rf[4] * rel[1] + Rf[7] * rel[2];
      const double lz = Rf[2] * rel[0] + Rf[5] * rel[1] + Rf[8] * rel[2];
      const double soleZ = m_->site_pos[3 * r.soleSite[side] + 2];
      if (along < 0.5 || lz > soleZ + 0.005) continue;
      const auto share = shareAmongFsrs(r.fsr[side], lx, ly, f6[0] * along);
      for (int k = 0; k < 4; ++k) fsr[4 * side + k] += share[k];
    }
  }
  for (int k = 0; k < 8; ++k)
    s.sensors[S::LFootFsrFrontLeft + k] = static_cast<float>(
        std::max(0.0, noisy(fsrReading(fsr[k] / g, v.fsrGain[k], v.fsrOffset[k]), config_.sensors.fsrNoise)));

  for (int b = 0; b < BUTTONS; ++b) s.sensors[BUTTON_SENSOR[b]] = r.buttons[b] ? 1.0f : 0.0f;
  s.sensors[S::BatteryCharge] = static_cast<float>(r.battery.charge());
  s.sensors[S::BatteryCurrent] = static_cast<float>(r.battery.current());
  s.sonar = r.sonar;
}

void SimWorld::sampleSonar(int robot) {
  namespace Sn = body::Sonar;
  Robot& r = *robots_[robot];
  if (r.sonarFailed) {
    r.sonar.fill(Sn::ERROR_VALUE);
    return;
  }
  const auto& groups = SONAR_GROUPS;
  const double half = config_.sensors.sonarHalfAngle * M_PI / 180;
  for (int side = 0; side < 2; ++side) {
    const mjtNum* p = d_->site_xpos + 3 * r.sonarSite[side];
    const mjtNum* R = d_->site_xmat + 9 * r.sonarSite[side];
    // Only what a ray can meet within the sonar's range matters (SonarRays.hpp); the margin
    // covers the 1e-4 m steps below.
    sonarRays_->near(d_, p, body::Sonar::MAX_RANGE + 0.05, sonarGeoms_);
    std::vector<double> hits;
    for (int ia = -2; ia <= 2; ++ia)
      for (int ib = -1; ib <= 1; ++ib) {
        const double a = half * ia / 2, b = half * ib / 2;
        const Vec3 local{std::cos(b) * std::cos(a), std::cos(b) * std::sin(a), std::sin(b)};
        const mjtNum dir[3] = {R[0] * local[0] + R[1] * local[1] + R[2] * local[2],
                               R[3] * local[0] + R[4] * local[1] + R[5] * local[2],
                               R[6] * local[0] + R[7] * local[1] + R[8] * local[2]};
        mjtNum start[3] = {p[0], p[1], p[2]};
        double travelled = 0;
        for (int tries = 0; tries < 8; ++tries) {  // step through the robot's own shell and the carpet
          int geom = -1;
          const mjtNum dist = sonarRays_->cast(d_, sonarGeoms_, start, dir, &geom);
          if (dist < 0) break;
          // Planes come whatever their group (as from mj_ray in MuJoCo 2.2), so check the group here too.
          const int group = m_->geom_group[geom];
          if (geomRobot_[geom] != robot && group >= 0 && group < mjNGROUP && groups[group]) {
            hits.push_back(travelled + dist);
            break;
          }
          travelled += dist + 1e-4;
          for (int i = 0; i < 3; ++i) start[i] += dir[i] * (dist + 1e-4);
        }
      }
    const std::vector<float> echoes = sonarEchoes(hits, Sn::ECHOES, Sn::MIN_RANGE, Sn::MAX_RANGE);
    for (std::size_t e = 0; e < Sn::ECHOES; ++e)
      r.sonar[Sn::index(side == 0 ? Sn::Left : Sn::Right, e)] = echoes[e];
  }
}

YuvFrame SimWorld::render(int robot, Camera camera) {
  const Robot& r = *robots_.at(robot);
  if (!renderer_) renderer_ = std::make_unique<CameraRenderer>(m_, config_.camera);
  return renderer_->render(m_, d_, r.camera[camera == Camera::Top ? 0 : 1], timeUs());
}

CameraPose SimWorld::cameraPose(int robot, Camera camera) const {
  const Robot& r = *robots_.at(robot);
  const int c = r.camera[camera == Camera::Top ? 0 : 1];
  CameraPose p;
  for (int i = 0; i < 3; ++i) p.position[i] = d_->cam_xpos[3 * c + i];
  for (int i = 0; i < 9; ++i) p.rotation[i] = d_->cam_xmat[9 * c + i];
  p.width = config_.camera.width;
  p.height = config_.camera.height;
  p.focalPx = (p.width / 2.0) / std::tan(config_.camera.hfovDeg * M_PI / 360.0);
  return p;
}

void SimWorld::push(int robot, const Vec3& impulse, double duration) {
  Robot& r = *robots_.at(robot);
  if (!(duration > 0)) throw std::invalid_argument("push duration must be > 0");
  r.pushForce = scale(impulse, 1 / duration);
  r.pushUntil = d_->time + duration - 1e-9;
}

void SimWorld::setButton(int robot, Button button, bool pressed) {
  Robot& r = *robots_.at(robot);
  const int b = static_cast<int>(button);
  r.buttons[b] = pressed;
  r.releaseAt[b] = -1;
  r.sensors.sensors[BUTTON_SENSOR[b]] = pressed ? 1.0f : 0.0f;
  publishSample(r, false);
}

void SimWorld::pressButton(int robot, Button button, double seconds) {
  setButton(robot, button, true);
  robots_.at(robot)->releaseAt[static_cast<int>(button)] = d_->time + seconds - 1e-9;
}

void SimWorld::setSonarFailed(int robot, bool failed) {
  robots_.at(robot)->sonarFailed = failed;
  sampleSonar(robot);
  robots_[robot]->sensors.sonar = robots_[robot]->sonar;
  publishSample(*robots_[robot], false);
}

void SimWorld::setJointTemperature(int robot, int joint, double celsius) {
  Robot& r = *robots_.at(robot);
  r.thermal.at(static_cast<std::size_t>(joint)).setTemperature(celsius);
  applyStiffness(robot, joint);
  r.sensors.jointTemperatures[joint] = static_cast<float>(celsius);
  publishSample(r, false);
}

void SimWorld::placeRobot(int robot, double x, double y, double theta, const JointValues& pose) {
  Robot& r = *robots_.at(robot);
  mjtNum* q = d_->qpos + r.rootQpos;
  q[0] = x / 1000;
  q[1] = y / 1000;
  q[2] = 0.5;
  q[3] = std::cos(theta / 2);
  q[4] = q[5] = 0;
  q[6] = std::sin(theta / 2);
  for (std::size_t j = 0; j < J::NUM; ++j) {
    const double a = std::clamp(static_cast<double>(pose.angles[j]), r.lower[j], r.upper[j]);
    d_->qpos[r.qpos[j]] = a;
    r.target[j] = r.setpoint[j] = a;
    d_->ctrl[r.actuator[j]] = a;
  }
  d_->qpos[r.coupledQpos] = d_->qpos[r.qpos[J::LHipYawPitch]];
  for (int i = 0; i < 6; ++i) d_->qvel[r.rootDof + i] = 0;
  for (std::size_t j = 0; j < J::NUM; ++j) d_->qvel[r.dof[j]] = 0;
  d_->qvel[r.coupledDof] = 0;
  // Lower the robot until its lowest sole corner touches the carpet.
  mj_kinematics(m_, d_);
  double lowest = 1e9;
  for (int g : r.footGeom) {
    const mjtNum* R = d_->geom_xmat + 9 * g;
    const mjtNum* size = m_->geom_size + 3 * g;
    const double z = d_->geom_xpos[3 * g + 2] -
                     (std::fabs(R[6]) * size[0] + std::fabs(R[7]) * size[1] + std::fabs(R[8]) * size[2]);
    lowest = std::min(lowest, z);
  }
  q[2] -= lowest;
  JointValues stiff = pose;
  for (float& a : stiff.angles) a = NAN;  // angles already set
  // A teleport: nothing still on its way to the motors or back from the sensors survives it.
  r.pending.clear();
  for (std::size_t j = 0; j < J::NUM; ++j) r.rampEndUs[j] = r.rampStartUs[j];
  applyCommand(r, stiff, timeUs());
  r.pushUntil = -1;
  r.held = false;
  forward();
  sampleSonar(robot);
  sampleSensors(robot, false);
  r.history.clear();
  publishSample(r, false);
}

void SimWorld::liftRobot(int robot, double x, double y, double heightMm) {
  Robot& r = *robots_.at(robot);
  mjtNum* q = d_->qpos + r.rootQpos;
  // Upright, facing +x, the soles about heightMm above the carpet.
  q[0] = x / 1000;
  q[1] = y / 1000;
  q[2] = 0.33 + heightMm / 1000;
  q[3] = 1;
  q[4] = q[5] = q[6] = 0;
  for (int i = 0; i < 7; ++i) r.heldRoot[i] = q[i];
  for (int i = 0; i < 6; ++i) d_->qvel[r.rootDof + i] = 0;
  r.held = true;
  r.pushUntil = -1;
  forward();
}

bool SimWorld::held(int robot) const { return robots_.at(robot)->held; }

void SimWorld::placeBall(double x, double y, double vx, double vy) {
  mjtNum* q = d_->qpos + ballQpos_;
  q[0] = x / 1000;
  q[1] = y / 1000;
  q[2] = config_.ball.radius / 1000;
  q[3] = 1;
  q[4] = q[5] = q[6] = 0;
  mjtNum* v = d_->qvel + ballDof_;
  v[0] = vx / 1000;
  v[1] = vy / 1000;
  v[2] = 0;
  // Rolling without slipping from the start: spin about the axis across the motion.
  const double r = config_.ball.radius / 1000;
  v[3] = -v[1] / r;
  v[4] = v[0] / r;
  v[5] = 0;
  forward();
}

ObjectTruth SimWorld::robotTruth(int robot) const {
  const Robot& r = *robots_.at(static_cast<std::size_t>(robot));
  ObjectTruth o;
  const mjtNum* l = d_->site_xpos + 3 * r.soleSite[0];
  const mjtNum* rr = d_->site_xpos + 3 * r.soleSite[1];
  o.x = (l[0] + rr[0]) / 2 * 1000;
  o.y = (l[1] + rr[1]) / 2 * 1000;
  o.z = d_->xpos[3 * r.torso + 2] * 1000;
  o.heading = heading(r.index);
  o.vx = d_->qvel[r.rootDof] * 1000;
  o.vy = d_->qvel[r.rootDof + 1] * 1000;
  o.fallen = fallen(r.index);
  return o;
}

ObjectTruth SimWorld::ballTruth() const {
  ObjectTruth b;
  b.x = d_->xpos[3 * ballBody_] * 1000;
  b.y = d_->xpos[3 * ballBody_ + 1] * 1000;
  b.z = d_->xpos[3 * ballBody_ + 2] * 1000;
  b.vx = d_->qvel[ballDof_] * 1000;
  b.vy = d_->qvel[ballDof_ + 1] * 1000;
  return b;
}

GroundTruthFrame SimWorld::groundTruth() const {
  GroundTruthFrame f;
  f.timeUs = timeUs();
  f.objects.reserve(robots_.size() + 1);
  for (const auto& rp : robots_) {
    ObjectTruth o = robotTruth(rp->index);
    o.object = "robot" + std::to_string(rp->index);
    f.objects.push_back(std::move(o));
  }
  ObjectTruth b = ballTruth();
  b.object = "ball";
  f.objects.push_back(std::move(b));
  return f;
}

void SimWorld::recordGroundTruth(const std::string& path, std::optional<std::int64_t> dcmOffsetUs) {
  truthWriter_ = std::make_unique<GroundTruthWriter>(path, dcmOffsetUs);
  truthWriter_->write(groundTruth());
}

bool SimWorld::fallen(int robot) const {
  const Robot& r = *robots_.at(robot);
  const mjtNum* R = d_->xmat + 9 * r.torso;
  return R[8] < std::cos(FALLEN_TILT) || d_->xpos[3 * r.torso + 2] < FALLEN_HEIGHT;
}

double SimWorld::robotMass(int robot) const { return robots_.at(robot)->mass; }
double SimWorld::torsoHeight(int robot) const { return d_->xpos[3 * robots_.at(robot)->torso + 2]; }

Team SimWorld::team(int robot) const { return robots_.at(static_cast<std::size_t>(robot))->team; }

double SimWorld::heading(int robot) const {
  const Robot& r = *robots_.at(robot);
  // Appendix A.2: the robot-relative frame's heading is the average of the feet directions.
  const mjtNum* Rl = d_->xmat + 9 * r.leftFoot;
  const mjtNum* Rr = d_->xmat + 9 * r.rightFoot;
  return units::normaliseAngle(static_cast<float>(std::atan2(Rl[3] + Rr[3], Rl[0] + Rr[0])));
}

}  // namespace sim
