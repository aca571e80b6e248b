// Ground truth: every robot's and the ball's true state, each DCM cycle, for tests and the
// evaluation tools to compare runswift's estimates against.
//
// File format (CSV, version 1). Lines starting with '#' are comments; the first other line is
// the header below; then one row per object per cycle:
//
//   time_us,object,x_mm,y_mm,z_mm,heading_rad,vx_mm_s,vy_mm_s,fallen
//
//  - time_us: simulation time at the end of the cycle (integer microseconds);
//  - object: "robot<i>" (i = 0.., the SimWorld index) or "ball";
//  - x_mm, y_mm: field frame (Appendix A; +x towards the yellow goal). For a robot this is the
//    point on the ground midway between its soles, the origin of the robot-relative frame
//    (Appendix A.2); for the ball, its centre;
//  - z_mm: a robot's torso height above the carpet, the ball centre's height;
//  - heading_rad: a robot's heading in (-pi, pi], the average direction of its two feet over
//    the ground (Appendix A.2's robot-relative frame); 0 for the ball;
//  - vx_mm_s, vy_mm_s: velocity over the ground (the torso's for a robot, the ball's centre);
//  - fallen: 1 if the robot is down (SimWorld::fallen), else 0; always 0 for the ball.
//
// A comment line "# dcm_offset_us=N" (written by the simulator) says how the DCM clock, which
// stamps runswift's sensor frames, camera frames and so its estimates, relates to time_us:
// DCM time = time_us + N exactly (N = 1 s + 10 ms x the start-up cycles, Simulation.hpp), so an
// estimate stamped d belongs with the row time_us = d - N.
#pragma once

#include <cstdint>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sim {

struct ObjectTruth {
  std::string object;  // "robot0", ..., "ball"
  double x = 0, y = 0, z = 0;  // mm
  double heading = 0;          // rad
  double vx = 0, vy = 0;       // mm/s
  bool fallen = false;
};

struct GroundTruthFrame {
  std::int64_t timeUs = 0;
  std::vector<ObjectTruth> objects;  // robots in index order, then the ball

  // The object named `object`, or nullptr. Only on a frame that outlives the pointer: on a
  // temporary (`world.groundTruth().find("ball")`) the pointer would dangle at the end of the
  // statement, so that does not compile; use at() there, which returns a copy.
  const ObjectTruth* find(const std::string& object) const&;
  const ObjectTruth* find(const std::string& object) const&& = delete;
  // The object named `object`; throws GroundTruthError naming it if the frame has none. A
  // reference into a frame that is kept, a copy out of a temporary one.
  const ObjectTruth& at(const std::string& object) const&;
  ObjectTruth at(const std::string& object) const&&;
};

inline constexpr const char* GROUND_TRUTH_HEADER = "time_us,object,x_mm,y_mm,z_mm,heading_rad,vx_mm_s,vy_mm_s,fallen";

class GroundTruthWriter {
 public:
  // Throws std::runtime_error if unwritable. `dcmOffsetUs`, if given, goes in as the
  // "# dcm_offset_us=N" line.
  explicit GroundTruthWriter(const std::string& path, std::optional<std::int64_t> dcmOffsetUs = {});
  void write(const GroundTruthFrame& frame);
  void flush();

 private:
  std::string path_;
  std::ofstream out_;
};

class GroundTruthError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads a whole file back into frames; throws GroundTruthError naming the file and line.
std::vector<GroundTruthFrame> readGroundTruth(const std::string& path);
// The file's "# dcm_offset_us=N" line, if it has one (files from before it was written do not).
std::optional<std::int64_t> readDcmOffsetUs(const std::string& path);

}  // namespace sim
