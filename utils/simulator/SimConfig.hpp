// Everything the simulated world is built from, with its defaults in one place: the 2010 SPL
// field (seed digest §3.2, the 2010 code release's SPLDefs: "all dimensions include line
// width"), the ball, the Nao model and its motors, the sensors and the cameras.
//
// Units: the field and ball in mm and g as the report's Appendix A and SPLDefs write them;
// physics parameters in SI (N m, rad, s, kg m^2) as MuJoCo takes them.
//
// Settings come in the project's INI form ([field] length=6050 is field.length); the
// simulator's source of truth for the world is config/simulator/spl2010.cfg.
#pragma once

#include <array>
#include <boost/program_options/options_description.hpp>
#include <boost/program_options/variables_map.hpp>
#include <stdexcept>
#include <string>

namespace sim {

using Rgba = std::array<float, 4>;

// §3.2 [C] SPLDefs.hpp. Every length is outer edge to outer edge of the white lines, so a
// line's centre lies lineWidth/2 inside the dimension.
struct FieldGeometry {
  float lineWidth = 50;               // mm, FIELD_LINE_WIDTH
  float length = 6050;                // mm, FIELD_LENGTH (goal line to goal line)
  float width = 4050;                 // mm, FIELD_WIDTH (side line to side line)
  float borderLength = 675;           // mm of carpet behind each goal line (FIELD_LENGTH_OFFSET, spec)
  float borderWidth = 675;            // mm of carpet beside each side line (the lab had 80)
  float goalBoxLength = 650;          // mm, GOAL_BOX_LENGTH (from the goal line)
  float goalBoxWidth = 2250;          // mm, GOAL_BOX_WIDTH
  float penaltyCrossX = 1200;         // mm, MARKER_CENTER_X: crosses at x = +-1200
  float penaltyCrossSize = 100;       // mm, MARKER_DIMENSIONS
  float centreCircleDiameter = 1250;  // mm, CENTER_CIRCLE_DIAMETER
  float goalPostDiameter = 100;       // mm, GOAL_POST_DIAMETER
  float goalBarDiameter = 50;         // mm, GOAL_BAR_DIAMETER (crossbar)
  float goalPostHeight = 800;         // mm, GOAL_POST_HEIGHT (top of the crossbar)
  float goalWidth = 1400;             // mm, GOAL_WIDTH, post centre to post centre
  float goalSupport = 400;            // mm, GOAL_SUPPORT_DIMENSIONS: the support triangle's legs
  // The yellow goal sits at +x of the world frame, the sky-blue one at -x. Ground truth is in
  // this world frame; a team defending the yellow goal sees the field rotated by pi.
  bool yellowGoalAtPositiveX = true;

  // Derived: the post centres, on the goal line with their back edge flush with the line's
  // outer edge (the 2010 code's GOAL_POST_ABS_X_DIST = FIELD_LENGTH/2 - 50).
  float goalPostX() const { return length / 2 - goalPostDiameter / 2; }
};

struct Colours {
  Rgba carpet{0.12f, 0.50f, 0.16f, 1};
  Rgba floor{0.20f, 0.20f, 0.20f, 1};  // beyond the carpet (§3.2: a black border at the venue)
  Rgba line{0.95f, 0.95f, 0.95f, 1};
  Rgba yellowGoal{0.95f, 0.85f, 0.10f, 1};
  Rgba blueGoal{0.25f, 0.65f, 0.95f, 1};  // sky-blue
  Rgba goalSupport{0.90f, 0.90f, 0.90f, 1};
  Rgba ball{1.00f, 0.45f, 0.05f, 1};      // orange
  Rgba robotBody{0.85f, 0.85f, 0.87f, 1};
  Rgba robotJoint{0.45f, 0.45f, 0.50f, 1};
  Rgba redBand{0.95f, 0.35f, 0.60f, 1};   // §3.2: pink for the red team
  Rgba blueBand{0.10f, 0.25f, 0.90f, 1};
};

struct BallConfig {
  float radius = 28;  // mm, BALL_RADIUS of the 2010 code release
  float mass = 55;    // g, the SPL's orange hockey ball
  float slidingFriction = 0.6f;
  // MuJoCo's rolling friction coefficient (m): the resisting torque is this times the normal
  // force. 0.0016 m decelerates a 28 mm solid ball by about 0.4 m/s^2 on the carpet, so a
  // 2 m/s kick rolls about 5 m.
  float rollingFriction = 0.0016f;
};

struct RobotModelConfig {
  std::string urdf;          // the Nao model; default from $RUNSWIFT_SHARED_DIR (see SimConfig.cpp)
  float armature = 0.003f;   // kg m^2 reflected rotor inertia per joint (gear ratio ~150-200)
  float damping = 0.05f;     // N m s/rad passive joint damping (gearbox), also when limp
  float frictionLoss = 0.02f;  // N m dry gear friction, also when limp
  float footFriction = 0.9f;   // rubber sole on felt carpet
  float bodyFriction = 0.6f;
};

// The position servo the DCM drives (§6.3: joint targets every 10 ms). A target slews at most
// at the joint's maximum velocity; the torque is kp (target - q) - kd qdot, limited by the
// motor's stall torque; stiffness scales the gains and the limit, as the DCM's Hardness
// scales the motor current, so stiffness 0 is limp.
struct MotorConfig {
  float saturationError = 0.08f;  // rad of error at which the servo reaches stall torque: kp = effort / this
  float dampingRatio = 0.02f;     // s: kd = kp * this
  float stallCurrent = 2.0f;      // A drawn at stall torque (current = |tau| / effort * this)
  float windingResistance = 3.0f; // ohm: heat = R I^2
  float thermalResistance = 6.0f; // K/W, winding to ambient
  float thermalCapacity = 50.0f;  // J/K: time constant R C = 300 s
  float ambientTemperature = 27.0f;  // deg C
  // §3.1.1: "the current flowing to the joint starts to be limited from 75 °C". The limit falls
  // linearly to nothing at the cut-off (an assumption: the report gives only the onset).
  float currentLimitTemperature = 75.0f;   // deg C
  float currentCutoffTemperature = 95.0f;  // deg C
};

struct PowerConfig {
  float capacity = 2.1f;       // A h (the Nao V3's 21.6 V pack)
  float idleCurrent = 1.0f;    // A drawn by the computer, boards and cameras
  float initialCharge = 1.0f;  // 0..1
};

struct SensorConfig {
  float accelNoise = 0;  // fraction of reading, 1 sigma (§6.14: +-1%)
  float gyroNoise = 0;   // fraction (§6.14: +-5%)
  float fsrNoise = 0;    // fraction (§6.14: +-20%)
  float sonarHalfAngle = 25;  // deg, half-width of the cone the ray fan covers
  unsigned seed = 1;
};

struct CameraConfig {
  int width = 640;    // §3.2 [C] IMAGE_WIDTH
  int height = 480;   // IMAGE_HEIGHT
  // Horizontal field of view: the 2010 code's PIXEL_SIZE 0.00126536 at focal length 1 (§3.2 [C]),
  // 2 atan(320 * PIXEL_SIZE) = 44.09 degrees, f = 790.3 px; the same as runswift's kinematics
  // (perception/kinematics/CameraIntrinsics.hpp), which found it fits real Nao frames better
  // than the 46.4 degrees the same code's horizon projection used.
  float hfovDeg = 44.0875f;
  float fps = 30;         // CAMERA_FRAMERATE, per camera
  float nearClip = 0.01f;  // m
  float farClip = 30.0f;   // m
  int multisamples = 0;    // offscreen anti-aliasing samples (0: off, faster)
  // Optional realism, all off by default.
  float noiseSigma = 0;         // Y/U/V grey levels, 1 sigma
  float blurExposure = 0;       // s of exposure to smear over while the head moves (0: no blur)
  float brightnessDrift = 0;    // random-walk step of the gain per frame (fraction)
  float whiteBalanceDrift = 0;  // random-walk step of the U/V offsets per frame (grey levels)
  unsigned seed = 1;
};

struct PhysicsConfig {
  int substeps = 5;  // per 10 ms DCM cycle: a 2 ms MuJoCo step
  int solverIterations = 50;
  // "euler" (semi-implicit; joint damping implicit) or "implicit" (also the servos' damping).
  // At 2 ms steps the servos are stable with Euler, which MuJoCo 2.2 runs 2-10x faster: its
  // implicit integrator factorises a dense matrix over all robots' joints.
  std::string integrator = "euler";
};

struct SimConfig {
  FieldGeometry field;
  Colours colours;
  BallConfig ball;
  RobotModelConfig robot;
  MotorConfig motor;
  PowerConfig power;
  SensorConfig sensors;
  CameraConfig camera;
  PhysicsConfig physics;
};

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The Nao model file used when none is set: $RUNSWIFT_SHARED_DIR/models/nao_v32.urdf, else the
// shared folder the build was configured with.
std::string defaultModelPath();

// The project's options convention: keys `section.key`, each with its default and help.
void addSimulatorOptions(boost::program_options::options_description& desc);
SimConfig simulatorConfig(const boost::program_options::variables_map& vm);
// The same over `base`: only the values not left at their defaults replace base's (so a
// command line can override a loaded file).
SimConfig simulatorConfig(const boost::program_options::variables_map& vm, const SimConfig& base);

// Reads an INI file of the keys above over `base`. An unknown key, a malformed value or a
// value out of range throws ConfigError naming the file, line and key.
SimConfig loadSimulatorConfig(const std::string& path, const SimConfig& base = SimConfig{});

// Throws ConfigError if a value is out of its range (negative lengths, a goal wider than the
// field, ...); `where` prefixes the message.
void validate(const SimConfig& c, const std::string& where);

}  // namespace sim
