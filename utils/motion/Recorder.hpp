// A walk recording: one row per 10 ms cycle of what FastWalk did and sensed (§6.8.5: the
// team tuned FastWalk on time series of the CoP, accelerometer, lift and step time) and the
// ground truth. CSV with a header; motion_plot draws it.
#pragma once

#include <fstream>
#include <string>

#include "SimRig.hpp"

namespace motiontools {

inline constexpr const char* RECORDING_HEADER =
    "t_s,x_mm,y_mm,heading_rad,torso_z_mm,fallen,forward,left,turn,left_phase,cycle_t_s,"
    "cop_x_mm,cop_y_mm,fil_cop_y_mm,acc_x_ms2,feedback_rad,lift_l_mm,lift_r_mm,last_step_s,"
    "odo_x_mm,odo_y_mm,odo_theta_rad,tilt_pitch_rad,tilt_roll_rad";

class Recorder {
 public:
  explicit Recorder(const std::string& path);  // throws std::runtime_error if unwritable
  void write(SimRig& rig);

 private:
  std::ofstream out_;
};

}  // namespace motiontools
