#include "SimConfig.hpp"

#include <boost/program_options/parsers.hpp>
#include <boost/program_options/value_semantic.hpp>
#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <variant>
#include <vector>

#include "utils/options.hpp"

#ifndef RUNSWIFT_SHARED_DIR_DEFAULT
#define RUNSWIFT_SHARED_DIR_DEFAULT "../shared"
#endif

namespace sim {

namespace po = boost::program_options;

namespace {

// One setting: its key, where it lives in a SimConfig, and its help text. The one table
// below serves the defaults, the option descriptions and the file loader alike.
using Target = std::variant<float*, int*, unsigned*, bool*, std::string*, Rgba*>;
struct Setting {
  const char* key;
  Target target;
  const char* help;
};

std::vector<Setting> settings(SimConfig& c) {
  FieldGeometry& f = c.field;
  Colours& k = c.colours;
  return {
      {"sim.profile", &c.profile, "ideal | realistic (issue 16: delays, real motors and sensors); later settings override it"},
      {"field.line_width", &f.lineWidth, "mm, white line width"},
      {"field.length", &f.length, "mm, goal line to goal line, outer edges"},
      {"field.width", &f.width, "mm, side line to side line, outer edges"},
      {"field.border_length", &f.borderLength, "mm of carpet behind each goal line"},
      {"field.border_width", &f.borderWidth, "mm of carpet beside each side line"},
      {"field.goal_box_length", &f.goalBoxLength, "mm, penalty box depth from the goal line"},
      {"field.goal_box_width", &f.goalBoxWidth, "mm, penalty box width"},
      {"field.penalty_cross_x", &f.penaltyCrossX, "mm, |x| of the penalty crosses"},
      {"field.penalty_cross_size", &f.penaltyCrossSize, "mm, penalty cross bar length"},
      {"field.centre_circle_diameter", &f.centreCircleDiameter, "mm, outer diameter"},
      {"field.goal_post_diameter", &f.goalPostDiameter, "mm"},
      {"field.goal_bar_diameter", &f.goalBarDiameter, "mm, crossbar diameter"},
      {"field.goal_post_height", &f.goalPostHeight, "mm, ground to top of the crossbar"},
      {"field.goal_width", &f.goalWidth, "mm, post centre to post centre"},
      {"field.goal_support", &f.goalSupport, "mm, legs of the goal's support triangles"},
      {"field.yellow_goal_at_positive_x", &f.yellowGoalAtPositiveX,
       "the yellow goal is at +x of the world frame (sky-blue at -x)"},
      {"colours.carpet", &k.carpet, "RGBA 0..1 of the carpet"},
      {"colours.floor", &k.floor, "RGBA beyond the carpet"},
      {"colours.line", &k.line, "RGBA of the field lines"},
      {"colours.yellow_goal", &k.yellowGoal, "RGBA"},
      {"colours.blue_goal", &k.blueGoal, "RGBA"},
      {"colours.goal_support", &k.goalSupport, "RGBA of the goal supports"},
      {"colours.ball", &k.ball, "RGBA"},
      {"colours.robot_body", &k.robotBody, "RGBA of the Nao's shell"},
      {"colours.robot_joint", &k.robotJoint, "RGBA of the Nao's joints"},
      {"colours.red_band", &k.redBand, "RGBA of the red (pink) team band"},
      {"colours.blue_band", &k.blueBand, "RGBA of the blue team band"},
      {"ball.radius", &c.ball.radius, "mm"},
      {"ball.mass", &c.ball.mass, "g"},
      {"ball.sliding_friction", &c.ball.slidingFriction, "ball-carpet sliding friction coefficient"},
      {"ball.rolling_friction", &c.ball.rollingFriction, "m, MuJoCo rolling friction coefficient"},
      {"robot.urdf", &c.robot.urdf, "the Nao model (URDF); empty: $RUNSWIFT_SHARED_DIR/models/nao_v32.urdf"},
      {"robot.armature", &c.robot.armature, "kg m^2 reflected motor inertia per joint"},
      {"robot.damping", &c.robot.damping, "N m s/rad passive joint damping"},
      {"robot.friction_loss", &c.robot.frictionLoss, "N m dry joint friction"},
      {"robot.foot_friction", &c.robot.footFriction, "sole-carpet friction coefficient"},
      {"robot.body_friction", &c.robot.bodyFriction, "shell friction coefficient"},
      {"motor.saturation_error", &c.motor.saturationError, "rad of error at which the servo reaches stall torque"},
      {"motor.damping_ratio", &c.motor.dampingRatio, "s, servo kd = kp * this"},
      {"motor.stall_current", &c.motor.stallCurrent, "A at stall torque"},
      {"motor.winding_resistance", &c.motor.windingResistance, "ohm"},
      {"motor.thermal_resistance", &c.motor.thermalResistance, "K/W winding to ambient"},
      {"motor.thermal_capacity", &c.motor.thermalCapacity, "J/K"},
      {"motor.ambient_temperature", &c.motor.ambientTemperature, "deg C"},
      {"motor.current_limit_temperature", &c.motor.currentLimitTemperature,
       "deg C from which a hot motor's current (torque) is limited"},
      {"motor.current_cutoff_temperature", &c.motor.currentCutoffTemperature,
       "deg C at which a hot motor's current limit reaches zero"},
      {"power.capacity", &c.power.capacity, "A h"},
      {"power.idle_current", &c.power.idleCurrent, "A drawn besides the motors"},
      {"power.initial_charge", &c.power.initialCharge, "0..1"},
      {"sensors.accel_noise", &c.sensors.accelNoise, "fraction, 1 sigma"},
      {"sensors.gyro_noise", &c.sensors.gyroNoise, "fraction, 1 sigma"},
      {"sensors.fsr_noise", &c.sensors.fsrNoise, "fraction, 1 sigma"},
      {"sensors.sonar_half_angle", &c.sensors.sonarHalfAngle, "deg, half-width of the sonar cone"},
      {"sensors.seed", &c.sensors.seed, "noise seed"},
      {"camera.width", &c.camera.width, "pixels"},
      {"camera.height", &c.camera.height, "pixels"},
      {"camera.hfov", &c.camera.hfovDeg, "deg, horizontal field of view"},
      {"camera.fps", &c.camera.fps, "frames per second per camera"},
      {"camera.near_clip", &c.camera.nearClip, "m"},
      {"camera.far_clip", &c.camera.farClip, "m"},
      {"camera.multisamples", &c.camera.multisamples, "anti-aliasing samples, 0 off"},
      {"camera.noise_sigma", &c.camera.noiseSigma, "grey levels of pixel noise, 1 sigma"},
      {"camera.blur_exposure", &c.camera.blurExposure, "s of exposure smeared while the head moves"},
      {"camera.brightness_drift", &c.camera.brightnessDrift, "random-walk step of the gain per frame"},
      {"camera.white_balance_drift", &c.camera.whiteBalanceDrift, "random-walk step of U/V per frame"},
      {"camera.rolling_shutter", &c.camera.rollingShutter, "s from the top row's exposure to the bottom row's (0: global shutter)"},
      {"camera.seed", &c.camera.seed, "noise seed"},
      {"venue.enabled", &c.venue.enabled, "a hall around the field: walls, windows, boards, tables, people, lamps"},
      {"venue.seed", &c.venue.seed, "which hall (its layout, colours and lamps)"},
      {"venue.wall_distance", &c.venue.wallDistance, "m from the carpet's edge to the walls"},
      {"venue.wall_height", &c.venue.wallHeight, "m"},
      {"venue.people", &c.venue.people, "people standing round the field"},
      {"venue.tables", &c.venue.tables, "tables beside the field"},
      {"venue.lamps", &c.venue.lamps, "ceiling spot lights"},
      {"venue.lamp_spread", &c.venue.lampSpread, "+- fraction of a lamp's brightness"},
      {"venue.shadows", &c.venue.shadows, "how many lamps cast shadows (each costs a render pass)"},
      {"physics.substeps", &c.physics.substeps, "MuJoCo steps per 10 ms DCM cycle"},
      {"physics.solver_iterations", &c.physics.solverIterations, "constraint solver iterations"},
      {"physics.integrator", &c.physics.integrator, "euler or implicit"},
      {"latency.command_ms", &c.latency.commandMs, "ms (a multiple of 10) from a pre-cycle's command to its effect"},
      {"latency.sensor_ms", &c.latency.sensorMs, "ms (a multiple of 10) from a sensor sample to the post-cycle reading it"},
      {"motor.torque_speed", &c.motor.torqueSpeed, "torque falls linearly to 0 at the no-load speed (URDF velocity)"},
      {"motor.stall_torque_factor", &c.motor.stallTorqueFactor, "the torque-speed line's stall torque, times the URDF effort"},
      {"motor.backlash", &c.motor.backlash, "rad, the gears' dead band (whole width)"},
      {"motor.gear_friction", &c.motor.gearFriction, "fraction of the stall torque lost as dry gear friction"},
      {"motor.target_slew", &c.motor.targetSlew, "the servo target slews at the no-load speed"},
      {"sensors.joint_encoder_bits", &c.sensors.jointEncoderBits, "joint encoder resolution in bits per turn, 0 exact (V3: 12)"},
      {"sensors.joint_noise", &c.sensors.jointNoise, "rad, 1 sigma of joint angle noise"},
      {"sensors.gyro_bias", &c.sensors.gyroBias, "rad/s, 1 sigma of each robot's gyro bias"},
      {"sensors.gyro_drift", &c.sensors.gyroDrift, "rad/s per sqrt(s), random walk of the gyro bias"},
      {"sensors.accel_bias", &c.sensors.accelBias, "m/s^2, 1 sigma of each robot's accelerometer bias"},
      {"sensors.fsr_gain", &c.sensors.fsrGain, "fraction, 1 sigma of each FSR pad's gain error"},
      {"sensors.fsr_offset", &c.sensors.fsrOffset, "kg, 1 sigma of each FSR pad's offset"},
      {"sensors.angle_from_filter", &c.sensors.angleFromFilter, "torso angles from the IMU filter, not the exact state"},
      {"sensors.angle_filter_time", &c.sensors.angleFilterTime, "s, the IMU filter's accelerometer time constant"},
      {"contact.carpet_friction", &c.contact.carpetFriction, "the carpet's friction coefficient"},
      {"contact.time_constant", &c.contact.timeConstant, "s, feet/carpet contact softness (solref), 0: MuJoCo's"},
      {"contact.damping_ratio", &c.contact.dampingRatio, "feet/carpet contact damping ratio (solref)"},
      {"variation.seed", &c.variation.seed, "robot-to-robot variation: robot i gets seed + i (0: nominal robots)"},
      {"variation.seeds", &c.variation.seeds, "per-robot variation seeds, comma-separated (robot 0 first; 0 nominal)"},
      {"variation.mass", &c.variation.mass, "+- fraction of a robot's link masses"},
      {"variation.strength", &c.variation.strength, "+- fraction of each motor's strength"},
      {"variation.friction_min", &c.variation.frictionMin, "lowest sole friction of a varied robot"},
      {"variation.friction_max", &c.variation.frictionMax, "highest sole friction of a varied robot"},
  };
}

std::string rgbaText(const Rgba& v) {
  std::ostringstream s;
  s << v[0] << ' ' << v[1] << ' ' << v[2] << ' ' << v[3];
  return s.str();
}

Rgba parseRgba(const std::string& text, const std::string& where) {
  std::istringstream in(text);
  Rgba v{};
  for (float& x : v)
    if (!(in >> x) || x < 0 || x > 1)
      throw ConfigError(where + ": expected four numbers 0..1 (R G B A), found '" + text + "'");
  std::string rest;
  if (in >> rest) throw ConfigError(where + ": expected four numbers 0..1 (R G B A), found '" + text + "'");
  return v;
}

// Options are registered with their value types (colours as text) so boost checks numbers.
void addOne(po::options_description& desc, const Setting& s) {
  std::visit(
      [&](auto* p) {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, Rgba>)
          desc.add_options()(s.key, po::value<std::string>()->default_value(rgbaText(*p)), s.help);
        else if constexpr (std::is_same_v<T, std::string>)
          desc.add_options()(s.key, po::value<std::string>()->default_value(*p), s.help);
        else
          desc.add_options()(s.key, po::value<T>()->default_value(*p), s.help);
      },
      s.target);
}

void readOne(const po::variables_map& vm, const Setting& s, const std::string& where) {
  if (!vm.count(s.key) || vm[s.key].defaulted()) return;
  std::visit(
      [&](auto* p) {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, Rgba>)
          *p = parseRgba(vm[s.key].as<std::string>(), where + s.key);
        else
          *p = vm[s.key].as<T>();
      },
      s.target);
}

}  // namespace

std::string defaultModelPath() {
  const char* env = std::getenv("RUNSWIFT_SHARED_DIR");
  const std::string dir = env && *env ? env : RUNSWIFT_SHARED_DIR_DEFAULT;
  return dir + "/models/nao_v32.urdf";
}

void addSimulatorOptions(po::options_description& desc) {
  SimConfig defaults;
  for (const Setting& s : settings(defaults)) addOne(desc, s);
}

SimConfig simulatorConfig(const po::variables_map& vm) { return simulatorConfig(vm, SimConfig{}); }

SimConfig simulatorConfig(const po::variables_map& vm, const SimConfig& base) {
  SimConfig c = base;
  // The profile first, so that every other option given overrides it.
  if (vm.count("sim.profile") && !vm["sim.profile"].defaulted()) {
    try {
      applyProfile(c, vm["sim.profile"].as<std::string>());
    } catch (const ConfigError& e) {
      throw ConfigError(std::string("simulator options: --sim.profile: ") + e.what());
    }
  }
  for (const Setting& s : settings(c)) readOne(vm, s, "");
  if (c.robot.urdf.empty()) c.robot.urdf = defaultModelPath();
  validate(c, "simulator options");
  return c;
}

SimConfig loadSimulatorConfig(const std::string& path, const SimConfig& base) {
  std::vector<options::FileEntry> entries;
  try {
    entries = options::parseIniFile(path);
  } catch (const options::Error& e) {
    throw ConfigError(e.what());
  }
  SimConfig c = base;
  // The profile first, wherever it stands in the file, so that the file's other keys override it.
  for (const options::FileEntry& e : entries)
    if (e.key == "sim.profile") {
      try {
        applyProfile(c, e.value);
      } catch (const ConfigError& err) {
        throw ConfigError(path + ":" + std::to_string(e.line) + ": sim.profile: " + err.what());
      }
    }
  std::vector<Setting> table = settings(c);
  for (const options::FileEntry& e : entries) {
    const std::string where = path + ":" + std::to_string(e.line) + ": ";
    const Setting* s = nullptr;
    for (const Setting& t : table)
      if (e.key == t.key) s = &t;
    if (!s) throw ConfigError(where + "unknown simulator setting '" + e.key + "'");
    std::visit(
        [&](auto* p) {
          using T = std::remove_pointer_t<decltype(p)>;
          if constexpr (std::is_same_v<T, Rgba>) {
            *p = parseRgba(e.value, where + e.key);
          } else if constexpr (std::is_same_v<T, std::string>) {
            *p = e.value;
          } else {
            po::options_description one;
            addOne(one, *s);
            po::variables_map vm;
            try {
              po::store(po::command_line_parser(std::vector<std::string>{"--" + e.key, e.value})
                            .options(one)
                            .run(),
                        vm);
              *p = vm[e.key].template as<T>();
            } catch (const po::error& err) {
              throw ConfigError(where + "bad value '" + e.value + "' for '" + e.key + "': " + err.what());
            }
          }
        },
        s->target);
  }
  if (c.robot.urdf.empty()) c.robot.urdf = defaultModelPath();
  validate(c, path);
  return c;
}

void applyProfile(SimConfig& c, const std::string& profile) {
  const SimConfig ideal;
  if (profile == "ideal") {
    c.latency = ideal.latency;
    c.motor.torqueSpeed = ideal.motor.torqueSpeed;
    c.motor.stallTorqueFactor = ideal.motor.stallTorqueFactor;
    c.motor.backlash = ideal.motor.backlash;
    c.motor.gearFriction = ideal.motor.gearFriction;
    c.motor.targetSlew = ideal.motor.targetSlew;
    const unsigned seed = c.sensors.seed;
    const float sonar = c.sensors.sonarHalfAngle;
    c.sensors = ideal.sensors;
    c.sensors.seed = seed;
    c.sensors.sonarHalfAngle = sonar;
  } else if (profile == "realistic") {
    // §3.1.1 / issue 16: 40 ms from the Motion thread's command to reading its effect: 20 ms
    // to the motors, 10 ms back from the sensors and the 10 ms cycle between.
    c.latency.commandMs = 20;
    c.latency.sensorMs = 10;
    c.motor.torqueSpeed = true;
    c.motor.backlash = 0.01f;       // estimate: 0.6 deg
    c.motor.gearFriction = 0.03f;   // estimate
    c.motor.targetSlew = false;
    c.sensors.accelNoise = 0.01f;   // §6.14
    c.sensors.gyroNoise = 0.05f;    // §6.14
    c.sensors.fsrNoise = 0.2f;      // §6.14
    c.sensors.jointEncoderBits = 12;  // Aldebaran: the V3's magnetic rotary encoders
    c.sensors.jointNoise = 0.0008f;   // estimate: about half a step
    c.sensors.gyroBias = 0.01f;       // estimates from here on
    c.sensors.gyroDrift = 0.001f;
    c.sensors.accelBias = 0.1f;
    c.sensors.fsrGain = 0.1f;
    c.sensors.fsrOffset = 0.05f;
    c.sensors.angleFromFilter = true;
  } else {
    throw ConfigError("unknown profile '" + profile + "' (ideal or realistic)");
  }
  c.profile = profile;
}

unsigned variationSeed(const VariationConfig& v, int index) {
  if (!v.seeds.empty()) {
    // The whole list is checked, whichever robot asks.
    // (a flag and a value, not std::optional: GCC 12 under ASan warns maybe-uninitialized on it)
    bool found = false;
    unsigned foundSeed = 0;
    int i = 0;
    std::size_t at = 0;
    while (at <= v.seeds.size()) {
      const std::size_t comma = std::min(v.seeds.find(',', at), v.seeds.size());
      const std::string item = v.seeds.substr(at, comma - at);
      std::size_t used = 0;
      unsigned long seed = 0;
      try {
        seed = std::stoul(item, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != item.size() || item.find('-') != std::string::npos || seed > 0xffffffffUL)
        throw ConfigError("variation.seeds: '" + item + "' (item " + std::to_string(i + 1) + " of '" + v.seeds +
                          "') is not a seed (a whole number >= 0)");
      if (i == index) found = true, foundSeed = static_cast<unsigned>(seed);
      ++i;
      at = comma + 1;
    }
    if (found) return foundSeed;
  }
  return v.seed == 0 ? 0 : v.seed + static_cast<unsigned>(index);
}

void validate(const SimConfig& c, const std::string& where) {
  auto fail = [&](const std::string& what) { throw ConfigError(where + ": " + what); };
  const FieldGeometry& f = c.field;
  auto positive = [&](float v, const char* key) {
    if (!(v > 0)) fail(std::string(key) + " must be > 0, is " + std::to_string(v));
  };
  positive(f.lineWidth, "field.line_width");
  positive(f.length, "field.length");
  positive(f.width, "field.width");
  positive(f.goalBoxLength, "field.goal_box_length");
  positive(f.goalBoxWidth, "field.goal_box_width");
  positive(f.penaltyCrossSize, "field.penalty_cross_size");
  positive(f.centreCircleDiameter, "field.centre_circle_diameter");
  positive(f.goalPostDiameter, "field.goal_post_diameter");
  positive(f.goalBarDiameter, "field.goal_bar_diameter");
  positive(f.goalPostHeight, "field.goal_post_height");
  positive(f.goalWidth, "field.goal_width");
  positive(f.goalSupport, "field.goal_support");
  if (f.borderLength < 0) fail("field.border_length must be >= 0");
  if (f.borderWidth < 0) fail("field.border_width must be >= 0");
  if (f.goalBoxWidth >= f.width) fail("field.goal_box_width must be less than field.width");
  if (f.goalBoxLength >= f.length / 2) fail("field.goal_box_length must be less than half field.length");
  if (f.goalWidth + f.goalPostDiameter >= f.width) fail("field.goal_width must fit in field.width");
  if (f.centreCircleDiameter >= f.width) fail("field.centre_circle_diameter must be less than field.width");
  if (f.penaltyCrossX <= 0 || f.penaltyCrossX >= f.length / 2) fail("field.penalty_cross_x must lie in the half");
  if (f.goalBarDiameter > f.goalPostHeight) fail("field.goal_bar_diameter exceeds field.goal_post_height");
  positive(c.ball.radius, "ball.radius");
  positive(c.ball.mass, "ball.mass");
  if (c.ball.slidingFriction < 0 || c.ball.rollingFriction < 0) fail("ball frictions must be >= 0");
  if (c.robot.armature < 0 || c.robot.damping < 0 || c.robot.frictionLoss < 0)
    fail("robot.armature, robot.damping and robot.friction_loss must be >= 0");
  positive(c.robot.footFriction, "robot.foot_friction");
  positive(c.robot.bodyFriction, "robot.body_friction");
  positive(c.motor.saturationError, "motor.saturation_error");
  if (c.motor.dampingRatio < 0) fail("motor.damping_ratio must be >= 0");
  positive(c.motor.stallCurrent, "motor.stall_current");
  positive(c.motor.windingResistance, "motor.winding_resistance");
  positive(c.motor.thermalResistance, "motor.thermal_resistance");
  positive(c.motor.thermalCapacity, "motor.thermal_capacity");
  if (!(c.motor.currentCutoffTemperature > c.motor.currentLimitTemperature))
    fail("motor.current_cutoff_temperature must be above motor.current_limit_temperature");
  positive(c.power.capacity, "power.capacity");
  if (c.power.idleCurrent < 0) fail("power.idle_current must be >= 0");
  if (c.power.initialCharge < 0 || c.power.initialCharge > 1) fail("power.initial_charge must be 0..1");
  if (c.sensors.accelNoise < 0 || c.sensors.gyroNoise < 0 || c.sensors.fsrNoise < 0)
    fail("sensor noise fractions must be >= 0");
  if (c.sensors.sonarHalfAngle < 0 || c.sensors.sonarHalfAngle >= 90)
    fail("sensors.sonar_half_angle must be 0..90");
  if (c.camera.width < 16 || c.camera.width > 4096 || c.camera.width % 2)
    fail("camera.width must be even and 16..4096 (YUV422 pairs pixels)");
  if (c.camera.height < 16 || c.camera.height > 4096) fail("camera.height must be 16..4096");
  if (!(c.camera.hfovDeg > 1 && c.camera.hfovDeg < 170)) fail("camera.hfov must be 1..170 degrees");
  positive(c.camera.fps, "camera.fps");
  if (!(c.camera.nearClip > 0 && c.camera.farClip > c.camera.nearClip))
    fail("camera.near_clip must be > 0 and less than camera.far_clip");
  if (c.camera.multisamples < 0 || c.camera.multisamples > 16) fail("camera.multisamples must be 0..16");
  if (c.camera.noiseSigma < 0 || c.camera.blurExposure < 0 || c.camera.brightnessDrift < 0 ||
      c.camera.whiteBalanceDrift < 0)
    fail("camera noise, blur and drift settings must be >= 0");
  if (c.camera.rollingShutter < 0 || c.camera.rollingShutter > 0.1f) fail("camera.rolling_shutter must be 0..0.1 s");
  if (c.venue.wallDistance < 1.5f || c.venue.wallDistance > 20)
    fail("venue.wall_distance must be 1.5..20 m (the boards, tables and people stand between the carpet and the walls)");
  if (c.venue.wallHeight < 1 || c.venue.wallHeight > 20) fail("venue.wall_height must be 1..20 m");
  if (c.venue.people < 0 || c.venue.people > 200) fail("venue.people must be 0..200");
  if (c.venue.tables < 0 || c.venue.tables > 50) fail("venue.tables must be 0..50");
  if (c.venue.lamps < 0 || c.venue.lamps > 6) fail("venue.lamps must be 0..6 (the renderer lights 8 at most: these, the sun and the headlight)");
  if (c.venue.shadows < 0 || c.venue.shadows > c.venue.lamps) fail("venue.shadows must be 0..venue.lamps");
  if (c.venue.lampSpread < 0 || c.venue.lampSpread >= 1) fail("venue.lamp_spread must be 0..1");
  if (c.physics.substeps < 1 || c.physics.substeps > 100) fail("physics.substeps must be 1..100");
  if (c.physics.solverIterations < 1) fail("physics.solver_iterations must be >= 1");
  if (c.physics.integrator != "euler" && c.physics.integrator != "implicit")
    fail("physics.integrator must be 'euler' or 'implicit', not '" + c.physics.integrator + "'");
  if (c.profile != "ideal" && c.profile != "realistic")
    fail("sim.profile must be 'ideal' or 'realistic', not '" + c.profile + "'");
  for (const auto& [ms, key] : {std::pair{c.latency.commandMs, "latency.command_ms"}, {c.latency.sensorMs, "latency.sensor_ms"}})
    if (ms < 0 || ms > 500 || ms % 10)
      fail(std::string(key) + " must be a multiple of 10 ms (the DCM cycle), 0..500, is " + std::to_string(ms));
  if (c.motor.backlash < 0 || c.motor.backlash > 0.2f) fail("motor.backlash must be 0..0.2 rad");
  if (!(c.motor.stallTorqueFactor >= 1 && c.motor.stallTorqueFactor <= 20))
    fail("motor.stall_torque_factor must be 1..20 (the stall torque is at least the URDF effort)");
  if (c.motor.gearFriction < 0 || c.motor.gearFriction >= 1) fail("motor.gear_friction must be 0..1 (a fraction of the stall torque)");
  if (c.sensors.jointEncoderBits != 0 && (c.sensors.jointEncoderBits < 4 || c.sensors.jointEncoderBits > 24))
    fail("sensors.joint_encoder_bits must be 0 (exact) or 4..24, is " + std::to_string(c.sensors.jointEncoderBits));
  if (c.sensors.jointNoise < 0 || c.sensors.gyroBias < 0 || c.sensors.gyroDrift < 0 || c.sensors.accelBias < 0 ||
      c.sensors.fsrGain < 0 || c.sensors.fsrOffset < 0)
    fail("sensors.joint_noise, gyro_bias, gyro_drift, accel_bias, fsr_gain and fsr_offset must be >= 0");
  positive(c.sensors.angleFilterTime, "sensors.angle_filter_time");
  positive(c.contact.carpetFriction, "contact.carpet_friction");
  if (c.contact.timeConstant < 0) fail("contact.time_constant must be >= 0 (0: MuJoCo's default)");
  positive(c.contact.dampingRatio, "contact.damping_ratio");
  if (c.contact.timeConstant > 0 && c.contact.timeConstant < 2 * 0.01f / static_cast<float>(c.physics.substeps))
    fail("contact.time_constant must be at least two physics steps (" +
         std::to_string(2 * 0.01 / c.physics.substeps) + " s), or MuJoCo's contacts go unstable");
  if (c.variation.mass < 0 || c.variation.mass >= 0.5f) fail("variation.mass must be 0..0.5");
  if (c.variation.strength < 0 || c.variation.strength >= 0.5f) fail("variation.strength must be 0..0.5");
  if (!(c.variation.frictionMin > 0 && c.variation.frictionMax >= c.variation.frictionMin))
    fail("variation.friction_min must be > 0 and at most variation.friction_max");
  try {
    (void)variationSeed(c.variation, 0);
  } catch (const ConfigError& e) {
    fail(e.what());
  }
}

}  // namespace sim
