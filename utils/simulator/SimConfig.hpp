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
  // Issue 16, the real motor (all off by default: the ideal servo above). Sources:
  //  - no-load speed: the URDF's joint velocity limits are Aldebaran's datasheet no-load
  //    speeds at the output (e.g. 4.16 rad/s for the leg pitch joints); the stall torque is
  //    the URDF's effort (Aldebaran's figure, the motor's stall torque through the gears).
  //  - backlash and gear friction: ESTIMATES (Aldebaran publishes neither; ~0.5 deg of play
  //    and a few percent of the stall torque lost in the gears are typical of small
  //    plastic/metal spur gearboxes of this ratio).
  // The DC motor's torque falls linearly from stall at rest to zero at the no-load speed
  // (the voltage limit); braking keeps the full stall torque (the current limit).
  bool torqueSpeed = false;
  // The motor's stall torque as a multiple of the URDF effort, for the torque-speed line (the
  // current limit stays the effort). 1: the effort is the stall torque, the harshest reading.
  // The model does not say whether Aldebaran's effort figure is the stall torque or a
  // continuous (nominal) one; if the latter, the real line starts several times higher and
  // only the fastest movements are limited (utils/motion/README.md measures both).
  float stallTorqueFactor = 1.0f;
  float backlash = 0;      // rad, the whole dead band the gears' play gives (+- half of it)
  float gearFriction = 0;  // fraction of the stall torque lost as dry friction in the gears
  // The target slews at the no-load speed (the ideal servo's stand-in for the motor's speed
  // limit); with torqueSpeed the physics limits the speed, so the realistic profile turns it off.
  bool targetSlew = true;
};

// Issue 16: the time between the Motion thread's command and its effect. On a Nao the DCM
// sends the pre-cycle's commands to the motor boards over the chest board's bus, and the
// sensors come back the same way; B-Human's walking engine assumes 40 ms from setting a joint
// to measuring it. Here a command acts commandMs after the pre-cycle that sent it and a
// sensor frame is read sensorMs after it was sampled, each in whole 10 ms DCM cycles; the
// 10 ms cycle itself comes on top (at 0/0 a command shows in the very next post-cycle).
struct LatencyConfig {
  int commandMs = 0;
  int sensorMs = 0;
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
  // Issue 16, the real sensors (all off by default). The V3's joints have 12-bit magnetic
  // rotary encoders (Aldebaran's datasheet): 2 pi / 4096 = 0.0015 rad a step. The noise,
  // biases, drift and FSR calibration spreads are ESTIMATES (not published), drawn per robot
  // from its variation seed (or from `seed` and its index when it has none).
  int jointEncoderBits = 0;  // 0: exact angles
  float jointNoise = 0;      // rad, 1 sigma, after quantisation
  float gyroBias = 0;        // rad/s, 1 sigma of each robot's constant bias per axis
  float gyroDrift = 0;       // rad/s per sqrt(s): the bias's random walk
  float accelBias = 0;       // m/s^2, 1 sigma of each robot's bias per axis
  float fsrGain = 0;         // fraction, 1 sigma of each pad's gain error
  float fsrOffset = 0;       // kg, 1 sigma of each pad's offset
  // Torso roll and pitch (InertialAngleX/Y) from a complementary filter of the (biased, noisy)
  // gyroscope and accelerometer, as the chest board computes them, instead of the exact state.
  bool angleFromFilter = false;
  float angleFilterTime = 1.0f;  // s: the time constant of the accelerometer's correction
};

// Issue 16: the feet on the carpet. MuJoCo takes the larger of two touching geoms' friction,
// and mixes their contact softness (solref: time constant and damping ratio).
struct ContactConfig {
  float carpetFriction = 0.5f;  // the carpet's own coefficient (was hard-coded)
  float timeConstant = 0;       // s, the feet's and carpet's solref time constant; 0: MuJoCo's 0.02
  float dampingRatio = 1;       // the solref damping ratio (used when timeConstant > 0)
};

// Issue 16: robot-to-robot variation. A robot with a seed (not 0) gets its own mass, motor
// strengths, foot friction and sensor biases drawn from it: one seed is the same robot
// every time, two seeds two robots. Ranges: the (mass +-5 %, each motor's strength
// +-10 %, friction 0.5-1.0), uniform.
struct VariationConfig {
  unsigned seed = 0;  // robot i's seed is seed + i (0: every robot nominal)
  std::string seeds;  // "3,7,9": robot 0 seed 3, robot 1 seed 7, ... (overrides `seed` for those)
  float mass = 0.05f;       // +- fraction of every link's mass (and inertia), one factor per robot
  float strength = 0.10f;   // +- fraction of each motor's stall torque and gain
  float frictionMin = 0.5f, frictionMax = 1.0f;  // the soles' friction coefficient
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
  // Rolling shutter (issue 16): s from the top row's exposure to the bottom row's; each row sees
  // the scene where the turning head pointed when that row was read (0: a global shutter).
  float rollingShutter = 0;
  unsigned seed = 1;
};

// The hall around the field (issue 16): walls with windows, advertising boards, tables and
// people around the carpet, ceiling lamps of uneven strength and, optionally, their shadows.
// Everything is seen by the cameras only (no collisions); one seed gives one hall.
struct VenueConfig {
  bool enabled = false;
  unsigned seed = 1;
  float wallDistance = 2.5f;  // m from the carpet's edge to the hall's walls
  float wallHeight = 4.0f;    // m
  int people = 14;            // standing round the field, between the boards and the walls
  int tables = 4;
  int lamps = 5;              // ceiling spot lights over the field (with the sun and the headlight: 8, GL's limit)
  float lampSpread = 0.35f;   // +- fraction of a lamp's brightness: uneven light
  // How many lamps (the first ones) cast shadows: each adds a shadow-map pass to every frame,
  // about 10 ms of OSMesa a frame on this machine (7 without), so one is the useful setting.
  int shadows = 0;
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
  // "ideal" (the defaults: no delays, ideal servos and sensors) or "realistic"
  // (applyProfile says what it sets). Settings given after it override it.
  std::string profile = "ideal";
  FieldGeometry field;
  Colours colours;
  BallConfig ball;
  RobotModelConfig robot;
  MotorConfig motor;
  PowerConfig power;
  SensorConfig sensors;
  CameraConfig camera;
  VenueConfig venue;
  PhysicsConfig physics;
  LatencyConfig latency;
  ContactConfig contact;
  VariationConfig variation;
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

// Sets the profile's settings (issue 16). "ideal": the built-in defaults of every setting the
// realistic profile touches. "realistic": command 20 ms + sensor 10 ms of latency (with the
// cycle, 40 ms from a command to reading its effect), the torque-speed curve, 0.6 deg of
// backlash, 3 % gear friction, no target slew; 12-bit encoders with 0.0008 rad of noise, the
// §6.14 noise (accelerometer 1 %, gyro 5 %, FSR 20 %), gyro bias 0.01 rad/s drifting
// 0.001 rad/s/sqrt(s), accelerometer bias 0.1 m/s^2, FSR gain 10 % and offset 0.05 kg, the
// torso angle from the IMU filter. Throws ConfigError for another name.
void applyProfile(SimConfig& c, const std::string& profile);

// Robot `index`'s variation seed (0: nominal) under c.variation; throws ConfigError if
// variation.seeds is malformed.
unsigned variationSeed(const VariationConfig& v, int index);

// Throws ConfigError if a value is out of its range (negative lengths, a goal wider than the
// field, ...); `where` prefixes the message.
void validate(const SimConfig& c, const std::string& where);

}  // namespace sim
