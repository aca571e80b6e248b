#include "perception/localisation/LocalisationConfig.hpp"

#include <boost/program_options.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

#include "utils/OptionTable.hpp"

namespace loc {

namespace po = boost::program_options;

namespace {

using FloatKey = options::RangeKey<LocalisationConfig, float>;
using IntKey = options::RangeKey<LocalisationConfig, int>;

using C = LocalisationConfig;
constexpr FloatKey FLOAT_KEYS[] = {
    {"localisation.edge.lengthoffset", &C::edgeLengthOffsetMm, 0, 2000, "carpet behind each goal line, mm (field edge, §5.3.1.1)"},
    {"localisation.edge.widthoffset", &C::edgeWidthOffsetMm, 0, 2000, "carpet beside each side line, mm"},
    {"localisation.playmargin", &C::playMarginMm, 0, 2000, "how far beyond the field lines a pose may be, mm"},
    {"localisation.outliergate", &C::outlierGate, 0.5f, 20, "§5.4 observation error above which it is an outlier (report 2.0)"},
    {"localisation.kidnapthreshold", &C::kidnapThreshold, 0.5f, 20, "§5.4 kidnap factor that hands over to the particle filter"},
    {"localisation.kidnapclip", &C::kidnapClip, 0.5f, 100, "most one observation's error counts in the kidnap factor"},
    {"localisation.globalrejectlost", &C::globalRejectLost, 0.05f, 1.01f, "recent share of two-post fixes refused that starts the particle filter (above 1: never)"},
    {"localisation.kidnapresume", &C::kidnapResume, 0, 20, "kidnap factor below which a particle filter the factor started is called off"},
    {"localisation.local.priorsd", &C::localPriorSdMm, 1, 5000, "Diagonal filter: fixed local-update gain's prior sd, mm ([C] 100)"},
    {"localisation.local.priorsddeg", &C::localPriorSdDeg, 0.1f, 180, "Diagonal filter: fixed local-update gain's prior sd, deg"},
    {"localisation.process.odomfrac", &C::odomFrac, 0, 2, "process noise: sd per mm walked ([C] 1/4)"},
    {"localisation.process.basesd", &C::baseSdMm, 0, 100, "Diagonal filter: sd added per 1/30 s, mm ([C] 0.3)"},
    {"localisation.process.basesddeg", &C::baseSdDeg, 0, 10, "Diagonal filter: sd added per 1/30 s, deg ([C] 0.001 rad)"},
    {"localisation.process.turnfrac", &C::turnFrac, 0, 2, "process noise: heading sd per rad turned ([C] 1/4)"},
    {"localisation.process.ekfbasesd", &C::ekfBaseSdMm, 0, 100, "Full filter: sd of the position random walk per 1/30 s, mm"},
    {"localisation.process.ekfbasesddeg", &C::ekfBaseSdDeg, 0, 10, "Full filter: sd of the heading random walk per 1/30 s, deg"},
    {"localisation.post.sd", &C::postSdMm, 1, 5000, "post distance noise floor, mm"},
    {"localisation.post.sddeg", &C::postSdDeg, 0.1f, 90, "post heading noise floor, deg"},
    {"localisation.post.angleweight", &C::postAngleWeight, 0, 1e6f, "§5.3.1.2 post choice: mm per rad^2 of heading error"},
    {"localisation.edge.sd", &C::edgeSdMm, 1, 5000, "field-edge distance noise floor, mm"},
    {"localisation.edge.sddeg", &C::edgeSdDeg, 0.1f, 90, "field-edge heading noise floor, deg"},
    {"localisation.edge.sddegperm", &C::edgeSdDegPerM, 0, 90, "field-edge heading sd added per metre of distance, deg"},
    {"localisation.edge.postmin", &C::edgePostMinMm, 0, 2000, "§5.4.2 edges closer to a post base than this are dropped, mm"},
    {"localisation.twopost.close", &C::closeRangeMm, 100, 10000, "§5.3.2.1 close range below this mean post distance, mm (2500)"},
    {"localisation.twopost.far", &C::farRangeMm, 100, 20000, "§5.3.2.1 far range (x only) above this mean post distance, mm"},
    {"localisation.global.sd", &C::globalSdMm, 1, 5000, "global fix position sd at 0 m, mm"},
    {"localisation.global.sdfrac", &C::globalSdFrac, 0, 1, "global fix position sd per mm of distance"},
    {"localisation.global.sddeg", &C::globalSdDeg, 0.1f, 90, "global fix heading sd, deg"},
    {"localisation.lines.clip", &C::lineClipMm, 10, 2000, "§5.3.1.3 a line point further than this costs this much, mm"},
    {"localisation.lines.inertia", &C::lineInertia, 0, 10, "§5.3.1.3 inertia: cost per mm^2 moved from the start"},
    {"localisation.lines.pointsd", &C::linePointSdMm, 1, 1000, "one field-line point's noise, mm"},
    {"localisation.lines.sdfloor", &C::lineSdFloorMm, 1, 1000, "smallest sd of a field-line fit, mm"},
    {"localisation.pf.collapse", &C::collapseMm, 10, 5000, "§5.5.6 bounding-box diagonal that collapses the particles, mm (600)"},
    {"localisation.pf.linestep", &C::lineStepMm, 20, 2000, "§5.5.4 particle spacing along an edge, mm ([C] 200)"},
    {"localisation.pf.circlestep", &C::circleStepMm, 20, 2000, "particle spacing on the two-post circle when the distances cannot place the robot on it, mm"},
    {"localisation.pf.handoversd", &C::handoverSdMm, 1, 5000, "Kalman sd when it adopts the particle, mm"},
    {"localisation.pf.handoversddeg", &C::handoverSdDeg, 0.1f, 180, "Kalman sd when it adopts the particle, deg"},
    {"localisation.ball.alpha", &C::ballRrAlpha, 0.01f, 1, "§5.6.1 robot-relative ball learning rate (0.6)"},
    {"localisation.ball.accelsd", &C::ballAccelSd, 0, 1e5f, "ball velocity change noise, mm/s^2"},
    {"localisation.ball.friction", &C::ballFriction, 0, 10, "rolling ball's velocity decay, 1/s"},
    {"localisation.ball.sd", &C::ballSdMm, 1, 5000, "ball observation noise floor, mm"},
    {"localisation.ball.timeout", &C::ballTimeoutS, 0.1f, 600, "ego ball forgotten after this long unseen, s"},
    {"localisation.obstacle.headingdeg", &C::obstacleHeadingDeg, 1, 180, "§5.7 match heading window, deg ([C] 15)"},
    {"localisation.obstacle.distfrac", &C::obstacleDistFrac, 0, 5, "§5.7 match distance window per mm of distance"},
    {"localisation.obstacle.sonarmax", &C::sonarMaxMm, 300, 2540, "sonar echoes beyond this are ignored, mm (§6: < 1 m)"},
    {"localisation.pickup.fsr", &C::pickupFsrKg, 0, 10, "total foot pressure below which the robot is off the ground, kg"},
    {"localisation.pickup.time", &C::pickupTimeS, 0.01f, 10, "time off the ground that means picked up, s"},
    {"localisation.fall.sd", &C::fallSdMm, 0, 5000, "position sd added when a fall's get-up ends, mm"},
    {"localisation.fall.sddeg", &C::fallSdDeg, 0, 180, "heading sd added when a fall's get-up ends, deg"},
};
constexpr IntKey INT_KEYS[] = {
    {"localisation.lines.minpoints", &C::lineMinPoints, 1, 1000, "§5.3.1.3 fewest line points for a field-line update"},
    {"localisation.pf.segments", &C::postSegments, 4, 360, "§5.5.4 particles around one post ([C] NUM_SEGMENTS 36)"},
    {"localisation.obstacle.maxlost", &C::obstacleMaxLost, 1, 100000, "§5.7 cycles unseen before an obstacle is dropped ([C] 250)"},
};

}  // namespace

void addLocalisationOptions(po::options_description& desc) {
  const LocalisationConfig d;
  auto add = desc.add_options();
  add("localisation.filter", po::value<std::string>()->default_value(d.fullCovariance ? "Full" : "Diagonal"),
      "pose filter: Diagonal (the report's §5.3, no covariance) or Full (EKF with x/y/theta covariance)");
  add("localisation.opponentgoal", po::value<std::string>()->default_value(d.opponentGoal == vision::Yellow ? "Yellow" : "Blue"),
      "colour of the goal at +x (the one we attack): Yellow or Blue");
  add("localisation.logfile", po::value<std::string>()->default_value(""),
      "write the estimates each perception cycle to this CSV file (for loc_eval); empty: none");
  add("localisation.obstacle.sonar", po::value<bool>()->default_value(d.useSonar), "§5.7 sonar echoes become obstacles");
  options::addRangeKeys(add, FLOAT_KEYS, d);
  options::addRangeKeys(add, INT_KEYS, d);
}

LocalisationConfig localisationConfig(const po::variables_map& vm) {
  LocalisationConfig c;
  if (vm.count("localisation.filter")) {
    const std::string f = vm["localisation.filter"].as<std::string>();
    if (f != "Diagonal" && f != "Full")
      throw std::invalid_argument("localisation.filter = '" + f + "': must be Diagonal or Full");
    c.fullCovariance = f == "Full";
  }
  if (vm.count("localisation.opponentgoal")) {
    const std::string g = vm["localisation.opponentgoal"].as<std::string>();
    if (g != "Yellow" && g != "Blue")
      throw std::invalid_argument("localisation.opponentgoal = '" + g + "': must be Yellow or Blue");
    c.opponentGoal = g == "Yellow" ? vision::Yellow : vision::Blue;
  }
  if (vm.count("localisation.logfile")) c.logFile = vm["localisation.logfile"].as<std::string>();
  if (vm.count("localisation.obstacle.sonar")) c.useSonar = vm["localisation.obstacle.sonar"].as<bool>();
  options::readRangeKeys(vm, FLOAT_KEYS, c);
  options::readRangeKeys(vm, INT_KEYS, c);
  if (c.farRangeMm < c.closeRangeMm)
    throw std::invalid_argument("localisation.twopost.far = " + std::to_string(c.farRangeMm) +
                                ": must not be below localisation.twopost.close = " + std::to_string(c.closeRangeMm));
  if (c.kidnapResume >= c.kidnapThreshold)
    throw std::invalid_argument("localisation.kidnapresume = " + std::to_string(c.kidnapResume) +
                                ": must be below localisation.kidnapthreshold = " + std::to_string(c.kidnapThreshold));
  return c;
}

}  // namespace loc
