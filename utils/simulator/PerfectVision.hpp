// "Perfect perception" (issue 15): the detections runswift's vision would report for one
// camera of one robot, made from the simulator's ground truth instead of rendered pixels, with
// a noise and dropout model calibrated on the rendered pipeline's measured errors
// (vision_calibrate; method and figures in README.md, "Perfect perception").
//
// What it reports, in runswift's VisionFrame (robot-relative, the frame localisation reads):
//  - the ball, when its centre projects into the image and it is within maxBallMm;
//  - goal posts whose base projects into the image (colour from the field; Left/Right when
//    both posts of a goal are in view, else Either), at most two, nearest first;
//  - field edges (the carpet's end, §5.3.1.1) with at least minEdgeSamples of their 100 mm
//    samples in the image, as the foot of the perpendicular from the robot; at most two;
//  - field-line points (sampled every 100 mm along every line and the centre circle) in the
//    image, at most 40, spread evenly;
//  - other robots whose feet project into the image, with their band colour.
// Not modelled: occlusion (a robot hides nothing), false positives, motion blur.
// Each detection of distance d (mm, on the ground) is dropped with probability
// 1 - detect(d), else its distance gets Gaussian noise of sd = sdMm + sdPerM * d / 1000 and
// its heading of sd headingSd (rad). The variances reported are the ones runswift's vision
// reports for such a detection (its formulas, BallDetector/GoalDetector/Vision/FieldLineDetector),
// so localisation weighs them as it weighs rendered ones.
#pragma once

#include <cstdint>
#include <random>

#include "SimWorld.hpp"
#include "perception/vision/VisionTypes.hpp"

namespace sim {

struct DetectionNoise {
  double sdMm = 0;        // distance noise at 0 m
  double sdPerM = 0;      // and its growth per metre of distance (mm per m)
  double headingSd = 0;   // rad
  double detectNear = 1;  // probability of a detection at 0 m ...
  double detectFar = 1;   // ... falling linearly to this at farMm
  double farMm = 6000;
  double detect(double dMm) const;
  double sd(double dMm) const { return sdMm + sdPerM * dMm / 1000; }
};

struct PerfectVisionModel {
  // The defaults are the fitted figures of README.md "Perfect perception" (vision_calibrate
  // --samples 1500 --seed 1); the robots' are not calibrated (a guess, said there).
  DetectionNoise ball{2, 5, 0.0006, 1.00, 0.20, 5000};
  DetectionNoise post{49, 0, 0.0073, 0.89, 0.91, 6000};
  DetectionNoise edge{5, 85, 0.058, 0.77, 0.88, 6000};
  DetectionNoise linePoint{24, 17, 0, 0.93, 0.88, 6000};
  DetectionNoise robot{80, 100, 0.05, 0.7, 0.5, 4000};
  double maxBallMm = 5000;  // no ball detection beyond (none was measured further)
  int minEdgeSamples = 4;   // 100 mm samples of an edge in the image for it to count
  bool noise = true;        // false: the exact geometry (the calibration's reference)
};

class PerfectVision {
 public:
  PerfectVision(const FieldGeometry& field, float ballRadiusMm, PerfectVisionModel model, unsigned seed);
  // The detections of robot's camera now (world after its last step); frame.camera = camera.
  void detect(const SimWorld& world, int robot, Camera camera, vision::VisionFrame& out);
  const PerfectVisionModel& model() const { return model_; }

 private:
  struct Segment {
    double ax, ay, bx, by;  // mm, field frame
  };
  FieldGeometry field_;
  float ballRadiusMm_;
  PerfectVisionModel model_;
  std::mt19937 rng_;
  std::vector<std::array<double, 2>> linePoints_;  // every field line, sampled (mm)
  std::vector<Segment> edges_;                     // the carpet's four ends
};

}  // namespace sim
