// Comparing vision's detections with hand labels (the `vision_eval` tool and the real-frame
// test): ball centre and radius, goal-post bases and sides, field edges, robots (§4.13). Label
// file format: tests/vision/bhuman2009.labels (its header explains each line).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "perception/vision/VisionTypes.hpp"

namespace vision::tools {

struct FrameLabels {
  enum class Ball { Unlabelled, Whole, Partial, None, Ignore } ball = Ball::Unlabelled;
  float ballU = 0, ballV = 0, ballR = 0;
  bool postsJudged = false;
  struct Post {
    Colour colour;
    PostSide side;
    float u, v;
  };
  std::vector<Post> posts;
  std::optional<std::array<float, 4>> edge;  // u0 v0 u1 v1
  bool robotsJudged = false;
  struct Robot {
    enum class Band { Red, Blue, None, Ignore } band;  // Ignore: neither to find nor false
    float u0, v0, u1, v1;                               // camera pixels, inclusive
  };
  std::vector<Robot> robots;
  bool heldOut = false;  // in the file's `held-out` block: nothing may be tuned on it
};

// Throws std::runtime_error naming the file and line.
std::map<std::string, FrameLabels> loadLabels(const std::string& path);

// The labels of the held-out block (heldOut true) or of the rest.
std::map<std::string, FrameLabels> selectBlock(const std::map<std::string, FrameLabels>& labels, bool heldOut);

struct Evaluation {
  // Ball.
  int wholeFrames = 0, wholeFound = 0;   // found: a ball within the labelled radius
  int noneFrames = 0, falsePositives = 0;  // a ball reported in a ball-free frame
  int misplaced = 0;                     // reported, but not on the labelled ball
  std::vector<float> centreErrors, radiusErrors;  // px, found balls only
  // Found balls: |radius distance - kinematic distance| / kinematic distance (%), and how
  // many had no radius distance at all (0).
  std::vector<float> radiusDistanceErrors;
  int radiusDistanceZero = 0;
  // Posts.
  int labelledPosts = 0, postsFound = 0, postsReported = 0, postsMatched = 0, sidesRight = 0;
  std::vector<float> postErrors;  // px, base position
  // Field edges.
  int edgeFrames = 0, edgeFound = 0;
  std::vector<float> edgeErrors;  // mean |dv| over the columns, px
  // Robots: a detection matches a labelled robot when its box centre lies in the labelled box
  // (each labelled robot matched once; a second detection on it is false). Detections centred
  // in an `ignore` box count neither way.
  int robotFrames = 0, labelledRobots = 0, robotsFound = 0, robotsReported = 0, robotsIgnored = 0;
  int robotsFalse = 0;                   // reported, not on a labelled robot
  int bandLabelled = 0, bandRight = 0;   // found robots whose band is visible, and right
  int robotsBeside = 0;                  // false ones within 1.5 box sizes of a labelled robot
  double robotRecall() const { return labelledRobots ? double(robotsFound) / labelledRobots : 0.0; }
  double robotPrecision() const {
    const int n = robotsReported - robotsIgnored;
    return n ? double(robotsFound) / n : 1.0;
  }

  std::string report() const;
};

Evaluation evaluate(const std::map<std::string, FrameLabels>& labels,
                    const std::map<std::string, VisionFrame>& detections, int imageWidth = 640);

}  // namespace vision::tools
