// Comparing vision's detections with hand labels (the `vision_eval` tool and the real-frame
// test): ball centre and radius, goal-post bases and sides, field edges. Label file format:
// tests/vision/bhuman2009.labels (its header explains each line).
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
};

// Throws std::runtime_error naming the file and line.
std::map<std::string, FrameLabels> loadLabels(const std::string& path);

struct Evaluation {
  // Ball.
  int wholeFrames = 0, wholeFound = 0;   // found: a ball within the labelled radius
  int noneFrames = 0, falsePositives = 0;  // a ball reported in a ball-free frame
  int misplaced = 0;                     // reported, but not on the labelled ball
  std::vector<float> centreErrors, radiusErrors;  // px, found balls only
  // Posts.
  int labelledPosts = 0, postsFound = 0, postsReported = 0, postsMatched = 0, sidesRight = 0;
  std::vector<float> postErrors;  // px, base position
  // Field edges.
  int edgeFrames = 0, edgeFound = 0;
  std::vector<float> edgeErrors;  // mean |dv| over the columns, px

  std::string report() const;
};

Evaluation evaluate(const std::map<std::string, FrameLabels>& labels,
                    const std::map<std::string, VisionFrame>& detections, int imageWidth = 640);

}  // namespace vision::tools
