// The simulated world: one to six Naos, the ball and the 2010 SPL field in MuJoCo, advanced
// one DCM cycle (10 ms, §6.3) at a time. This is the interface the DCM glue (SimDcm, later)
// drives: each cycle it hands over each robot's JointValues, steps, and copies out each
// robot's SensorValues; at 30 frames/s it renders each camera.
//
// Frames and units: the world frame is the field frame of the report's Appendix A with +x
// towards the yellow goal (SimConfig::field.yellowGoalAtPositiveX); robot poses and the ball
// are set and reported in mm and rad. Sensors follow SensorValues.hpp; the accelerometer
// follows the Nao's sign: it reports the negated specific force, so a robot standing still
// reads AccZ = -9.81 m/s^2 and leaning forward raises AccX (§6.8: "as the robot leans forward
// ... the x-accelerometer also shows an increase").
//
// Not thread-safe: one thread owns a SimWorld (rendering binds an OSMesa context to it).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "GroundTruth.hpp"
#include "Pose.hpp"
#include "RobotXml.hpp"
#include "SimConfig.hpp"
#include "YuvFrame.hpp"
#include "types/JointValues.hpp"
#include "types/SensorValues.hpp"

struct mjModel_;
struct mjData_;

namespace sim {

class CameraRenderer;
class SonarRays;

enum class Camera { Top, Bottom };
enum class Button { Chest, LeftFootLeft, LeftFootRight, RightFootLeft, RightFootRight };

// STAND (§6.3.1): "legs with a 60° knee bend and equal hip and ankle bends of -30°", arms
// down at the sides with the forearms forward, every joint at `stiffness`.
JointValues standPose(float stiffness = 1.0f);

struct RobotSetup {
  Team team = Team::Red;
  double x = 0, y = 0;  // mm, field frame
  double theta = 0;     // rad, heading
  JointValues pose = standPose(1.0f);  // initial joint angles and stiffnesses
  // Issue 16: this robot's variation seed (0: the one config.variation gives robot i).
  unsigned variationSeed = 0;
};

// What a robot's variation seed made of it (issue 16), for tests and benchmarks.
struct RobotVariation {
  unsigned seed = 0;  // 0: nominal
  double massScale = 1;
  std::array<double, body::Joints::NUM> strength{};  // stall torque factor per motor
  double footFriction = 0;
  std::array<double, 2> gyroBias{};   // rad/s, x and y
  std::array<double, 3> accelBias{};  // m/s^2
  std::array<double, 8> fsrGain{}, fsrOffset{};  // per pad (left foot's four, then the right's)
};

// A camera's pose as MuJoCo holds it: position (m) and rotation whose columns are the
// camera's right, up and backward axes in the world (it looks along -column 2).
struct CameraPose {
  Vec3 position;
  Mat3 rotation;
  double focalPx;  // pinhole focal length in pixels, from the horizontal field of view
  int width, height;
};

class SimWorld {
 public:
  // Builds the world from the config (field, model file) and places the robots. Throws
  // ConfigError or UrdfError naming what is wrong, std::runtime_error if MuJoCo rejects it.
  SimWorld(const SimConfig& config, const std::vector<RobotSetup>& robots);
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  int robotCount() const { return static_cast<int>(robots_.size()); }
  const SimConfig& config() const { return config_; }

  // One DCM cycle: config.physics.substeps MuJoCo steps of 10 ms / substeps, then every
  // robot's sensors are sampled (sonar every 10th cycle, §6.15: every 100 ms).
  void step10ms();
  std::int64_t timeUs() const { return cycle_ * 10'000; }
  std::uint64_t cycle() const { return cycle_; }

  // The sensors sampled at the end of the last cycle (or at placement); with
  // config.latency.sensorMs, the ones sampled that long before (issue 16).
  const SensorValues& sensors(int robot) const;
  // The newest sample whatever the sensor latency.
  const SensorValues& sensorsNow(int robot) const;

  // The joint targets for the coming cycles: angles in rad (clamped to the joint limits),
  // stiffness 0..1; a stiffness < 0 leaves that joint's stiffness as it is. With
  // config.latency.commandMs they act that much later (issue 16). `reachUs` (world time, as
  // timeUs()): the DCM's timed command, the angles reached then by linear interpolation from
  // the targets of the moment the command acts (NaoQi's "ClearAll"); a time not in the future
  // is reached at once, as the DCM does with a command for the past.
  void command(int robot, const JointValues& joints, std::optional<std::int64_t> reachUs = {});

  const RobotVariation& variation(int robot) const;

  // Renders one camera now, as YUV422 (YUYV) stamped with the simulation time.
  YuvFrame render(int robot, Camera camera);
  CameraPose cameraPose(int robot, Camera camera) const;

  // Perturbations and the people around the field.
  // A push: `impulse` (N s, world frame) spread over `duration` seconds at the torso's centre
  // of mass height.
  void push(int robot, const Vec3& impulse, double duration = 0.05);
  void setButton(int robot, Button button, bool pressed);
  void pressButton(int robot, Button button, double seconds);  // released again after `seconds`
  void setSonarFailed(int robot, bool failed);  // §6.15: the sonar sticks at 0.02 m
  // Sets a joint's winding temperature (deg C), e.g. to start a scenario with hot knees.
  void setJointTemperature(int robot, int joint, double celsius);

  // Teleports a robot (mm, rad) standing on its soles in `pose`, at rest.
  void placeRobot(int robot, double x, double y, double theta, const JointValues& pose);
  // Puts the ball on the ground at (x, y) mm rolling with (vx, vy) mm/s.
  void placeBall(double x, double y, double vx = 0, double vy = 0);
  // Lifts a robot as a referee does a penalised one: held upright in the air at (x, y) with its
  // soles about heightMm above the carpet (the feet leave the ground, as §6.15's pick-up
  // detection needs) until the next placeRobot(). Its joints keep following its commands.
  void liftRobot(int robot, double x, double y, double heightMm = 250);
  bool held(int robot) const;

  // Every robot's and the ball's true state now.
  GroundTruthFrame groundTruth() const;
  // One robot's, or the ball's, true state now as groundTruth() gives it, without building the
  // whole frame (the per-cycle referee and perfect perception ask this; `object` left empty).
  ObjectTruth robotTruth(int robot) const;
  ObjectTruth ballTruth() const;
  // Writes one ground-truth frame per cycle to `path` from now on (GroundTruth.hpp format).
  // `dcmOffsetUs`: the file's dcm_offset_us line (GroundTruth.hpp), if the caller knows it.
  void recordGroundTruth(const std::string& path, std::optional<std::int64_t> dcmOffsetUs = {});

  // Fallen: the torso's up axis more than 50 degrees from vertical, or the torso below 15 cm.
  bool fallen(int robot) const;
  double robotMass(int robot) const;  // kg
  double torsoHeight(int robot) const;  // m
  double heading(int robot) const;      // rad, the robot-relative frame's (Appendix A.2), as in groundTruth()
  Team team(int robot) const;

  // For tests and tools that need MuJoCo itself, and the generated MJCF text.
  const mjModel_* model() const { return m_; }
  const std::string& mjcf() const { return xml_; }
  // Read through it (or reset its timers): a write to qpos or qvel would leave the next step
  // reusing a stale forward pass (physicsStep).
  mjData_* data() { return d_; }

 private:
  struct Robot;
  void sampleSensors(int robot, bool newCycle);
  void publishSample(Robot& r, bool newCycle);
  // mj_forward, remembering that d_ now matches its qpos and qvel (physicsStep may reuse it).
  void forward();
  void physicsStep(bool reuseForward);
  void applyCommand(Robot& r, const JointValues& joints, std::int64_t reachUs);
  void setupVariation(Robot& r, unsigned seed);
  void sampleSonar(int robot);
  void applyStiffness(int robot, int joint);
  int siteId(const std::string& name) const;
  int bodyId(const std::string& name) const;

  SimConfig config_;
  std::string xml_;
  std::mt19937 rng_;
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  bool forwarded_ = false;  // d_'s derived quantities are those of its qpos and qvel
  std::vector<std::unique_ptr<Robot>> robots_;
  int ballBody_ = -1;
  int ballQpos_ = -1, ballDof_ = -1;
  std::vector<int> geomRobot_;  // robot index owning each geom, -1 for the world
  std::unique_ptr<SonarRays> sonarRays_;
  std::vector<int> sonarGeoms_;  // sampleSonar's geoms near the sensor, kept between calls
  std::uint64_t cycle_ = 0;
  std::unique_ptr<CameraRenderer> renderer_;
  std::unique_ptr<GroundTruthWriter> truthWriter_;
};

}  // namespace sim
