#include "perception/vision/VisionConfig.hpp"

#include <boost/program_options.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

namespace po = boost::program_options;

namespace vision {

namespace {

struct IntKey {
  const char* key;
  int CameraSettings::*field;
  int min, max;
  const char* help;
};

const IntKey INT_KEYS[] = {
    {"vision.auto_exposure", &CameraSettings::autoExposure, 0, 1, "1: the camera's automatic exposure (§4.8 sets it by hand: 0)"},
    {"vision.auto_white_balance", &CameraSettings::autoWhiteBalance, 0, 1, "1: automatic white balance"},
    {"vision.exposure", &CameraSettings::exposure, -1, 65535, "exposure: as low as blur allows (§4.8); -1 driver default"},
    {"vision.gain", &CameraSettings::gain, -1, 65535, "gain; -1 driver default"},
    {"vision.brightness", &CameraSettings::brightness, -1, 65535, "brightness; -1 driver default"},
    {"vision.contrast", &CameraSettings::contrast, -1, 65535, "contrast; -1 driver default"},
    {"vision.saturation", &CameraSettings::saturation, -1, 65535, "saturation; -1 driver default"},
    {"vision.hue", &CameraSettings::hue, -1, 65535, "hue; -1 driver default"},
    {"vision.red_balance", &CameraSettings::redBalance, -1, 65535, "red balance; -1 driver default"},
    {"vision.blue_balance", &CameraSettings::blueBalance, -1, 65535, "blue balance; -1 driver default"},
};

// Every VisionParams threshold as an option (the WalkConfig table's way): its key, its field
// (an int or a float one), the range it must lie in and what it is; the default is
// VisionParams's. Grouped by the report's stage: edge §4.10, regions §4.11, robots §4.13, ball
// §4.14, goals §4.15.
struct ParamKey {
  const char* key;
  int VisionParams::*intField;
  float VisionParams::*floatField;
  float min, max;
  const char* help;
};

std::string number(float v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

const ParamKey PARAM_KEYS[] = {
    ParamKey{"vision.edge.min_green_top_columns", &VisionParams::minGreenTopColumns, nullptr, 0, 160, "§4.10: green at the top of this many columns and no edge found: the whole image is field"},
    ParamKey{"vision.edge.ransac_iterations", &VisionParams::ransacIterations, nullptr, 1, 1000, "§4.10: RANSAC iterations of the field-edge fit"},
    ParamKey{"vision.edge.ransac_inlier", nullptr, &VisionParams::ransacInlierSal, 0, 20, "§4.10: max distance of a RANSAC inlier (saliency px)"},
    ParamKey{"vision.edge.ransac_min_inliers", &VisionParams::ransacMinInliers, nullptr, 2, 160, "§4.10: fewer inliers: no line"},
    ParamKey{"vision.edge.green_run", &VisionParams::greenRunToAccept, nullptr, 1, 120, "§4.10: greens in a row a field-edge candidate needs"},
    ParamKey{"vision.edge.black_lookahead", &VisionParams::blackLookahead, nullptr, 0, 120, "§4.10: rows below a green run searched for the black border"},
    ParamKey{"vision.edge.line_at_top_rows", &VisionParams::lineAtTopRows, nullptr, 0, 120, "§4.10: white above green within this many top rows is a field line, not the edge"},
    ParamKey{"vision.regions.edge_margin", &VisionParams::edgeMargin, nullptr, 0, 120, "§4.11: rows above the field edge still scanned"},
    ParamKey{"vision.regions.unclassified_run_end", &VisionParams::unclassifiedRunEnd, nullptr, 1, 120, "§4.11: unclassified pixels that end an orange run"},
    ParamKey{"vision.regions.min_unclassified_run", &VisionParams::minUnclassifiedRun, nullptr, 1, 120, "§4.11.1: shorter all-unclassified runs are dropped"},
    ParamKey{"vision.regions.join_gap", &VisionParams::joinGap, nullptr, 0, 160, "§4.11.1: REGION_JOIN_GAP (saliency px)"},
    ParamKey{"vision.regions.join_gap_on_edge", &VisionParams::joinGapOnFieldEdge, nullptr, 0, 160, "§4.11.1: REGION_JOIN_GAP_ON_FIELD_EDGE"},
    ParamKey{"vision.regions.run_length_ratio", nullptr, &VisionParams::runLengthRatio, 1, 100, "§4.11.1: runs join if their lengths are within 1/r..r"},
    ParamKey{"vision.regions.min_width", &VisionParams::minRegionWidth, nullptr, 1, 160, "§4.11.2: narrower regions are dropped"},
    ParamKey{"vision.regions.min_edge_height", &VisionParams::minFieldEdgeRegionHeight, nullptr, 0, 120, "§4.11.2: min height of a region on the field edge"},
    ParamKey{"vision.regions.vertical_line_max_width", &VisionParams::verticalLineMaxWidth, nullptr, 1, 160, "§4.11.2: widest vertical field line (saliency px)"},
    ParamKey{"vision.robots.colours_below", &VisionParams::robotColoursRequiredBelow, nullptr, 0, 1000, "§4.13: NUM_ROBOT_COLOURS_REQUIRED_BELOW"},
    ParamKey{"vision.robots.colours_above", &VisionParams::robotColoursRequiredAbove, nullptr, 0, 1000, "§4.13: NUM_ROBOT_COLOURS_REQUIRED_ABOVE"},
    ParamKey{"vision.robots.rows_above", &VisionParams::robotRowsAbove, nullptr, 0, 120, "§4.13: NUM_ROWS_ABOVE"},
    ParamKey{"vision.robots.min_width", &VisionParams::minRobotWidth, nullptr, 1, 160, "§4.13: MIN_ROBOT_REGION_WIDTH"},
    ParamKey{"vision.robots.min_white", &VisionParams::minWhiteInRobot, nullptr, 0, 1000, "§4.13: MIN_NUM_WHITE_IN_ROBOT"},
    ParamKey{"vision.ball.fine_scan", &VisionParams::fineScanThreshold, nullptr, 0, 100000, "§4.14: FINE_SCAN_THRESHOLD (region pixels)"},
    ParamKey{"vision.ball.large_scan", &VisionParams::largeScanThreshold, nullptr, 0, 100000, "§4.14: LARGE_SCAN_THRESHOLD (region pixels)"},
    ParamKey{"vision.ball.edge_v", &VisionParams::ballEdgeV, nullptr, 1, 255, "§4.14: |V(p+1) - V(p-1)| of a ball edge"},
    ParamKey{"vision.ball.noise_green_distance", &VisionParams::noiseGreenDistance, nullptr, 0, 640, "§4.14: green within this many px of a region"},
    ParamKey{"vision.ball.noise_max_pixels", &VisionParams::noiseMaxPixels, nullptr, 0, 100000, "§4.14: noise pixels"},
    ParamKey{"vision.ball.circle_repeats", &VisionParams::circleRepeats, nullptr, 1, 1000, "§4.14.2: NUM_CENTRE_REPEATS"},
    ParamKey{"vision.ball.circle_trims", &VisionParams::circleTrims, nullptr, 0, 1000, "§4.14.2: edge points trimmed"},
    ParamKey{"vision.ball.max_radius", nullptr, &VisionParams::maxBallRadius, 1, 640, "§4.14: largest ball radius (camera px)"},
    ParamKey{"vision.ball.min_radius", nullptr, &VisionParams::minBallRadius, 0, 640, "§4.14: MINIMUM_BALL_RADIUS (camera px)"},
    ParamKey{"vision.ball.min_extent", &VisionParams::minBallExtent, nullptr, 0, 640, "§4.14: MINIMUM_BALL_WIDTH (camera px)"},
    ParamKey{"vision.ball.missed_robot_edge_rows", &VisionParams::missedRobotEdgeRows, nullptr, 0, 480, "§4.14.3: top or bottom rows (camera rows)"},
    ParamKey{"vision.ball.radius_mm", nullptr, &VisionParams::ballRadiusMm, 1, 500, "digest §3.1: BALL_RADIUS (mm)"},
    ParamKey{"vision.ball.distance_tolerance_mm", nullptr, &VisionParams::ballDistanceTolerance, 0, 20000, "§4.14.3: kinematics further than radius distance + this: dropped (mm)"},
    ParamKey{"vision.goals.y_hist_min", &VisionParams::yHistMin, nullptr, 0, 1000, "§4.15: Y_HIST_MAX_LIMIT"},
    ParamKey{"vision.goals.x_hist_min", &VisionParams::xHistMin, nullptr, 0, 1000, "§4.15: X_HIST_MAX_LIMIT (saliency px of post per column)"},
    ParamKey{"vision.goals.edge_bottom", &VisionParams::goalEdgeBottom, nullptr, 0, 765, "§4.15: |dY|+|dU|+|dV| of a post's base"},
    ParamKey{"vision.goals.edge_top", &VisionParams::goalEdgeTop, nullptr, 0, 765, "§4.15: the same for the top"},
    ParamKey{"vision.goals.edge_side", &VisionParams::goalEdgeSide, nullptr, 0, 765, "§4.15: the same for the sides"},
    ParamKey{"vision.goals.min_width", &VisionParams::minGoalWidth, nullptr, 0, 640, "§4.15: MINIMUM_GOAL_WIDTH (camera px)"},
    ParamKey{"vision.goals.min_height", &VisionParams::minGoalHeight, nullptr, 0, 480, "§4.15: MINIMUM_GOAL_HEIGHT (partial posts)"},
    ParamKey{"vision.goals.min_total_height", &VisionParams::minTotalGoalHeight, nullptr, 0, 480, "§4.15: MINIMUM_TOTAL_GOAL_HEIGHT (top and base seen)"},
    ParamKey{"vision.goals.min_ratio", nullptr, &VisionParams::minGoalRatio, 0, 100, "§4.15: MINIMUM_GOAL_RATIO height / width"},
    ParamKey{"vision.goals.min_partial_ratio", nullptr, &VisionParams::minGoalPartialRatio, 0, 100, "§4.15: MINIMUM_GOAL_PARTIAL_RATIO"},
    ParamKey{"vision.goals.hist_end", &VisionParams::histGoalEndThresh, nullptr, 0, 1000, "§4.15: a column with more goal pixels continues the goal"},
    ParamKey{"vision.goals.hist_sep", &VisionParams::histGoalSepThresh, nullptr, 0, 1000, "§4.15: HIST_GOAL_SEP_THRESH"},
    ParamKey{"vision.goals.hist_skip", &VisionParams::histSkipAllowance, nullptr, 0, 1000, "§4.15: HIST_SKIP_ALLOWANCE"},
    ParamKey{"vision.goals.post_diameter_mm", nullptr, &VisionParams::goalPostDiameterMm, 1, 1000, "digest §3.1: GOAL_POST_DIAMETER (mm)"},
    ParamKey{"vision.goals.max_width_distance_mm", nullptr, &VisionParams::maxWidthDistanceMm, 0, 20000, "§4.15: MAX_DIST_FOR_GOAL_POST_WIDTH (mm)"},
    ParamKey{"vision.goals.horizon_margin", nullptr, &VisionParams::horizonMarginPx, 0, 480, "§4.15.4: near to the horizon (camera px)"},
    ParamKey{"vision.goals.body_margin", &VisionParams::bodyMarginPx, nullptr, 0, 480, "§4.6: a post's bottom this near the robot's own body is not its base (camera px)"},
};

}  // namespace

void addVisionOptions(po::options_description& desc) {
  const VisionConfig d;
  desc.add_options()
      ("vision.camera", po::value<std::string>()->default_value(d.camera), "camera seam: nao (V4L2), sim (the simulator's rendered frames), perfect (the simulator's ground-truth detections, no pixels), replay or none (no frames)")
      ("vision.top_device", po::value<std::string>()->default_value(d.topDevice), "V4L2 device of the top camera")
      ("vision.bottom_device", po::value<std::string>()->default_value(d.bottomDevice), "V4L2 device of the bottom camera")
      ("vision.colour_table", po::value<std::string>()->default_value(d.colourTable), "colour table file (.ctable, §4.8)")
      ("vision.camera_controls", po::value<std::string>()->default_value(""),
       "more V4L2 controls, \"cid:value,...\" with cid counted from V4L2_CID_BASE");
  desc.add_options()
      ("vision.sim_shm_name", po::value<std::string>()->default_value(d.simShmName),
       "camera=sim or perfect: the simulator's camera block of this robot (shared memory)")
      ("vision.sim_timeout_ms", po::value<int>()->default_value(d.simTimeoutMs),
       "camera=sim: no block or no new frame for this long is a camera error (ms)");
  const CameraSettings s;
  for (const auto& k : INT_KEYS) desc.add_options()(k.key, po::value<int>()->default_value(s.*k.field), k.help);
  const VisionParams p;
  for (const auto& k : PARAM_KEYS) {
    if (k.intField)
      desc.add_options()(k.key, po::value<int>()->default_value(p.*k.intField), k.help);
    else
      desc.add_options()(k.key, po::value<float>()->default_value(p.*k.floatField), k.help);
  }
}

VisionConfig visionConfig(const po::variables_map& vm) {
  VisionConfig c;
  c.camera = vm["vision.camera"].as<std::string>();
  if (c.camera != "nao" && c.camera != "sim" && c.camera != "perfect" && c.camera != "replay" && c.camera != "none")
    throw std::invalid_argument("vision.camera: \"" + c.camera + "\" is not nao, sim, perfect, replay or none");
  c.topDevice = vm["vision.top_device"].as<std::string>();
  c.bottomDevice = vm["vision.bottom_device"].as<std::string>();
  c.colourTable = vm["vision.colour_table"].as<std::string>();
  if (c.colourTable.empty()) throw std::invalid_argument("vision.colour_table: empty path");
  for (const auto& k : INT_KEYS) {
    const int v = vm[k.key].as<int>();
    if (v < k.min || v > k.max)
      throw std::invalid_argument(std::string(k.key) + ": " + std::to_string(v) + " is outside " +
                                  std::to_string(k.min) + ".." + std::to_string(k.max));
    c.settings.*k.field = v;
  }
  for (const auto& k : PARAM_KEYS) {
    const float v = k.intField ? static_cast<float>(vm[k.key].as<int>()) : vm[k.key].as<float>();
    if (!(v >= k.min && v <= k.max))  // NaN too
      throw std::invalid_argument(std::string(k.key) + ": " + number(v) + " is outside " + number(k.min) + ".." +
                                  number(k.max));
    if (k.intField)
      c.params.*k.intField = vm[k.key].as<int>();
    else
      c.params.*k.floatField = v;
  }
  c.settings.extra = parseCameraControls(vm["vision.camera_controls"].as<std::string>());
  c.simShmName = vm["vision.sim_shm_name"].as<std::string>();
  if (c.simShmName.size() < 2 || c.simShmName[0] != '/' || c.simShmName.find('/', 1) != std::string::npos)
    throw std::invalid_argument("vision.sim_shm_name: \"" + c.simShmName + "\" is not a shared-memory name (/name)");
  c.simTimeoutMs = vm["vision.sim_timeout_ms"].as<int>();
  if (c.simTimeoutMs <= 0)
    throw std::invalid_argument("vision.sim_timeout_ms: " + std::to_string(c.simTimeoutMs) + " must be positive");
  return c;
}

}  // namespace vision
