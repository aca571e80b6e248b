// Localisation's configuration (keys localisation.*), defaults in one place: the struct below.
// `addLocalisationOptions` declares every key with its default and help; `localisationConfig`
// reads them back and checks their ranges, naming the key on error (std::invalid_argument).
#pragma once

#include <string>

#include "perception/vision/Colour.hpp"
#include "types/FieldGeometry.hpp"
#include "utils/ProgramOptionsFwd.hpp"

namespace loc {

struct LocalisationConfig {
  // localisation.filter: Diagonal is the report's filter (§5.3: a variance per axis, local
  // updates move the state only); Full is an EKF with the x/y/theta covariance the report
  // lacks (§5.3.1.2 names it as the single-post update's weakness).
  bool fullCovariance = true;
  vision::Colour opponentGoal = vision::Yellow;  // the goal at +x (localisation.opponentgoal)
  // Carpet beyond the lines: the field edge of §5.3.1.1 is the end of the green.
  float edgeLengthOffsetMm = field::LENGTH_OFFSET;  // behind each goal line (the SPL spec)
  float edgeWidthOffsetMm = field::WIDTH_OFFSET;    // beside each side line (the simulator: 675)
  // Where a robot can be: the field inside its lines and this far beyond them. A robot that
  // leaves the field is penalised (SPL 2010 rules), so no pose further out is believed: particles
  // are not made there, global fixes there are refused and the estimate is held inside. In the
  // simulator a single-post particle set collapsed 0.8 m behind the goal line.
  float playMarginMm = 400;

  // §5.4 outlier test and kidnap factor.
  float outlierGate = 2.0f;       // normalised observation error above which it is an outlier
  // Chosen in the simulator's striker runs (tests/behaviour/score_bench.sh, 5 runs, 6525
  // frames with the pose within 200 mm): the factor's p50 0.83, p90 1.84, p99 3.94, so 2.5
  // started the particle filter on ~5 % of the frames of a robot that knew where it was. 4
  // missed the kidnap of LocalisationTest (carried 2 m, turned, no odometry: a few
  // observations still fit by chance); 3.0 with a clip of 6 catches it. The false starts
  // left are called off by kidnapResume below; pick-ups start it at once (REF_PICKUP).
  float kidnapThreshold = 3.0f;   // kidnap factor above which the particle filter takes over
  float kidnapClip = 6.0f;        // most one observation adds to the factor's average
  // Below this the Kalman filter is trusted again and a particle filter the factor started is
  // called off (hysteresis: the report's filter never went back).
  float kidnapResume = 1.0f;
  // Share of the recent two-post fixes refused as outliers above which the estimate is taken to
  // be lost and the particle filter started (a wrong estimate locks out what would correct it).
  float globalRejectLost = 0.8f;
  // Report-mode local updates: fixed gain k = prior / (prior + obsvar) ([C] prior sd 100 mm).
  float localPriorSdMm = 100;
  float localPriorSdDeg = 10;
  // Process noise (§5.3, [C]) per 1/30 s: sd += odomFrac * (|f| + |s|) + baseSdMm.
  float odomFrac = 0.25f;
  float baseSdMm = 0.3f;
  float baseSdDeg = 0.0573f;      // [C] 0.001 rad
  float turnFrac = 0.25f;
  // The EKF's process noise: variance grows by (odomFrac*moved)^2 + ekfBaseSdMm^2 per 1/30 s.
  float ekfBaseSdMm = 3;
  float ekfBaseSdDeg = 0.3f;
  // Observation noise floors (added to vision's own variances).
  float postSdMm = 100;
  float postSdDeg = 3;
  float edgeSdMm = 100;
  float edgeSdDeg = 4;
  // A far edge lies near the horizon, where a pixel of slope turns its ground line by degrees:
  // in the simulator edges 4-5 m away came out 20 degrees off. Heading sd grows per metre.
  float edgeSdDegPerM = 4;
  float postAngleWeight = 1000;   // §5.3.1.2 post choice: mm per rad^2 of heading error
  // §5.3.2.1 two-post update.
  float closeRangeMm = 2500;      // average post distance below which the close-range case applies
  float farRangeMm = 4000;        // and above which only the distance from the goal line is used
  float globalSdMm = 120;         // a global fix's position sd at 0 m, plus globalSdFrac * distance
  float globalSdFrac = 0.05f;
  float globalSdDeg = 5;
  // §5.3.1.3 field lines.
  int lineMinPoints = 6;
  float lineClipMm = 250;         // a point further from any line than this counts as this far
  float lineInertia = 0.02f;      // mm^2 of mean cost per mm^2 moved from the start
  float linePointSdMm = 60;       // one line point's position noise (sets the fit's variance)
  float lineSdFloorMm = 40;       // the fit's sd is never smaller
  // §5.4.2 an edge this close (mm, on the ground) to a post's base is the post's, not the field's.
  float edgePostMinMm = 300;
  // §5.5 particle filter.
  float collapseMm = 600;         // §5.5.6 bounding-box diagonal that collapses to one particle
  float lineStepMm = 200;         // §5.5.4 [C] LINE_STEP
  float circleStepMm = 100;       // particle spacing on a two-post circle without a width-wise fix
  int postSegments = 36;          // §5.5.4 [C] NUM_SEGMENTS
  float handoverSdMm = 250;       // the Kalman filter's sd when it takes the particle over
  float handoverSdDeg = 10;
  // §5.6 balls.
  float ballRrAlpha = 0.6f;       // §5.6.1 learning rate
  float ballAccelSd = 500;        // mm/s^2: how much the ball's velocity may change
  float ballFriction = 0.5f;      // 1/s: the rolling ball's velocity decays by this rate
  float ballSdMm = 40;            // observation noise floor
  float ballTimeoutS = 5;         // after this long unseen the ego ball is forgotten
  // §5.7 obstacles.
  int obstacleMaxLost = 250;      // [C] MAX_ROBOT_LOST_COUNT, cycles
  float obstacleHeadingDeg = 15;  // [C] MAX_OBS_HYPOTH_DIFF
  float obstacleDistFrac = 0.3f;  // and within this fraction of the distance (+ 200 mm)
  bool useSonar = true;
  float sonarMaxMm = 1000;        // §6: sonar is reliable below 1 m
  // Pick-up by the feet (§5.5: the robot lifted is kidnapped): total FSR below this for so long.
  float pickupFsrKg = 0.5f;
  float pickupTimeS = 0.3f;
  // A fall and its get-up (DEAD, GETUP_FRONT, GETUP_BACK from Motion) turn and move the robot
  // by what no odometry reports: when they end, the pose's sd grows by these (0: unchanged).
  // Realistic tours: after a get-up the heading kept was 59 degrees off, the refusals of the
  // posts and lines that would have mended it took 3.5-10 s and the particle filter to undo.
  float fallSdMm = 200;
  float fallSdDeg = 45;
  // localisation.logfile: one CSV row of the estimates per perception cycle (utils/localisation
  // loc_eval reads it against the simulator's ground truth); empty: none.
  std::string logFile;
};

void addLocalisationOptions(boost::program_options::options_description& desc);
// Throws std::invalid_argument naming the key and the allowed range.
LocalisationConfig localisationConfig(const boost::program_options::variables_map& vm);

}  // namespace loc
