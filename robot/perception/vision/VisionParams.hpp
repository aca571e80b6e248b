// Every threshold of the pipeline, with its default in one place. [C] marks a value taken from
// the 2010 code release where the report gives none (digest §1.4, V7-V13); [T] a value tuned
// on the real B-Human frames here (see config/vision/README.md), where the report names a
// threshold without its value; [S] a value chosen on the simulator's frames. Saliency pixels are 4x4 camera pixels (§4.9).
#pragma once

namespace vision {

struct VisionParams {
  // §4.10 field edge.
  int minGreenTopColumns = 25;     // [C] MIN_GREEN_THRESHOLD: green at the top of so many
                                   // columns and no edge found: the whole image is field
  int ransacIterations = 40;       // [T]
  float ransacInlierSal = 1.0f;    // [T] max distance of an inlier (saliency px)
  int ransacMinInliers = 12;       // [T] fewer: no line
  int greenRunToAccept = 2;        // [T] a candidate needs this many greens in a row (JPEG noise)
  int blackLookahead = 8;          // [T] rows below a green run searched for the black border
  int lineAtTopRows = 12;          // [S] green under no more than this many rows of white from
                                   // the top of the view: a field line crossing the top of the
                                   // image (the head looking down), not the field's edge

  // §4.11 region builder.
  int edgeMargin = 2;              // [T] rows above the fitted field edge still scanned: a
                                   // ball on the goal line sits on the edge (§4.17)
  int unclassifiedRunEnd = 3;      // [T] "a few" unclassified pixels end an orange run
  int minUnclassifiedRun = 10;     // §4.11.1: shorter all-unclassified runs are dropped
  int joinGap = 5;                 // [C] REGION_JOIN_GAP
  int joinGapOnFieldEdge = 12;     // [C] REGION_JOIN_GAP_ON_FIELD_EDGE
  float runLengthRatio = 2.0f;     // §4.11.1 [C] AVERAGE_SCAN_LENGTH_THRESH: 1/2x..2x
  int minRegionWidth = 3;          // §4.11.2
  int minFieldEdgeRegionHeight = 10;  // §4.11.2
  int verticalLineMaxWidth = 50;   // §4.11.2 (saliency px)

  // §4.13 robots.
  int robotColoursRequiredBelow = 15;  // [C] NUM_ROBOT_COLOURS_REQUIRED_BELOW
  int robotColoursRequiredAbove = 3;   // [C] NUM_ROBOT_COLOURS_REQUIRED_ABOVE
  int robotRowsAbove = 15;             // [C] NUM_ROWS_ABOVE
  int minRobotWidth = 4;               // [C] MIN_ROBOT_REGION_WIDTH
  int minWhiteInRobot = 5;             // [C] MIN_NUM_WHITE_IN_ROBOT
  // Stage 2's blobs of band colour (RobotDetector.hpp; [T] on frames 000-119 only, issue 17).
  int robotPostMinRows = 8;            // [T] a blob this tall and 3x taller than wide: a post
  int robotBarMinCols = 16;            // [T] this wide and 8x wider than tall: a crossbar
  int robotGroupGapCols = 6;           // [T] blobs this close (saliency px) are one robot
  int robotGroupGapRows = 8;           // [T]
  int minRobotColourPixels = 3;        // [T] saliency pixels of band colour in a robot (2 rows+)
  int robotFeetAboveEdgeRows = 2;      // [T] feet (green) from this far above the field edge
  int robotMaxGreenAboveTenths = 3;    // [T] at most 3/10 green between colours and field edge
  int robotMaxBlackPercent = 25;       // [T] of the pixels from the colours down to the feet (a dark
                                       // wall shows between the legs)
  int robotMaxOrangePercent = 20;      // [T]
  int robotBandMinFillPercent = 35;    // [T] red (the pink band) fills at least this much of its
                                       // box; less is shade or background (simulated bands >= 47)
  float robotHeightMm = 580;           // digest §3.1: a standing Nao V3 (573 mm) and its hair
  float robotMinSpan = 0.3f;           // [T] colours reach this part of the height above the feet
  float robotMaxSpan = 1.1f;           // [T] colours higher than this: not the robot (crossbar)
  float robotMaxWidth = 1.3f;          // [T] colours wider than this times the height
  float robotMinWidth = 0.12f;         // [T] narrower: a curtain's or a post's edge
  float robotMinWidthAtSide = 0.25f;   // [T] colours touching a side border: at least this wide
  float robotMinColourOfHeightSq = 0.005f;  // [T] colour pixels per (height in saliency px)^2
  int robotFewColourPixels = 7;        // [T] fewer colour pixels than this ...
  float robotFewColourOfHeightSq = 0.008f;  // [T] ... must cover this part of the height^2
  int robotFewFillPercent = 20;        // [T] ... or fill this much of their box (a band)
  float robotSparseMaxWidth = 0.8f;    // [T] colours wider than this times the height ...
  int robotSparseFillPercent = 5;      // [T] ... must fill this much of their box
  float robotMinInViewAtTop = 0.1f;    // [T] colours cut by the top border: this much in view
  int robotMinWhitePercent = 30;       // [T] white from the colours to the feet (colours in view)
  int robotMinWhitePercentCut = 5;     // [T] the same, colours cut by the top border

  // §4.14 ball.
  int fineScanThreshold = 15;      // [C] FINE_SCAN_THRESHOLD (region pixels)
  int largeScanThreshold = 150;    // [C] LARGE_SCAN_THRESHOLD
  int ballEdgeV = 30;              // [T] |V(p+1) - V(p-1)| of a ball edge
  int noiseGreenDistance = 10;     // §4.14: green within 10 px of a region
  int noiseMaxPixels = 100;        // §4.14
  int circleRepeats = 40;          // §4.14.2 [C] NUM_CENTRE_REPEATS
  int circleTrims = 15;            // §4.14.2
  float maxBallRadius = 130;       // [T] camera px ([C] 82 was tuned for the 2010 robots'
                                   // closest balls; the real frames hold balls of radius 90+)
  float minBallRadius = 2;         // [C] MINIMUM_BALL_RADIUS
  int minBallExtent = 3;           // [C] MINIMUM_BALL_WIDTH (camera px)
  int missedRobotEdgeRows = 20;    // §4.14.3: "top or bottom 20 rows" (camera rows)
  float ballRadiusMm = 28;         // digest §3.1 BALL_RADIUS
  float ballDistanceTolerance = 2000;  // §4.14.3: kinematics > radius distance + 2 m: drop

  // §4.15 goal posts.
  int yHistMin = 3;                // [C] Y_HIST_MAX_LIMIT
  int xHistMin = 10;               // [C] X_HIST_MAX_LIMIT (saliency px of post per column)
  int goalEdgeBottom = 60;         // [T] |dY|+|dU|+|dV| of a post's base
  int goalEdgeTop = 90;            // [T] "significantly larger" for the top
  int goalEdgeSide = 45;           // [T] the sides
  int minGoalWidth = 3;            // [C] MINIMUM_GOAL_WIDTH (camera px)
  int minGoalHeight = 20;          // [C] MINIMUM_GOAL_HEIGHT: partial posts
  int minTotalGoalHeight = 90;     // [C] MINIMUM_TOTAL_GOAL_HEIGHT: top and base seen
  float minGoalRatio = 1.5f;       // [C] MINIMUM_GOAL_RATIO height / width
  float minGoalPartialRatio = 0.7f;  // [C] MINIMUM_GOAL_PARTIAL_RATIO
  int histGoalEndThresh = 0;       // [T] ([C] HIST_GOAL_END_THRESH 1): a column with more goal
                                   // pixels continues the goal. The 50 mm crossbar is one
                                   // saliency row tall from ~2.5 m on; at 1 a lone post's
                                   // crossbar was lost and its side undecided (simulated frames)
  int histGoalSepThresh = 7;       // [C] HIST_GOAL_SEP_THRESH
  int histSkipAllowance = 3;       // [C] HIST_SKIP_ALLOWANCE
  float goalPostDiameterMm = 100;  // digest §3.1 GOAL_POST_DIAMETER
  float maxWidthDistanceMm = 4500;  // [C] MAX_DIST_FOR_GOAL_POST_WIDTH
  float horizonMarginPx = 20;      // §4.15.4: "near to the horizon"
  // §4.6: a post's bottom this close to the robot's own body rows is the body's edge, not the
  // base (the box model's few mm of spare and the camera pose's error, in camera px).
  int bodyMarginPx = 6;
};

}  // namespace vision
