// The estimates as CSV, one row per perception cycle, for loc_eval (utils/localisation):
//   time_us,frame,x_mm,y_mm,theta_rad,var_xx,var_xy,var_yy,var_tt,mode,converged,kidnap,
//   particles,ball_valid,ball_x,ball_y,ball_vx,ball_vy,ballrr_x,ballrr_y,ball_seen_us,obstacles,
//   updates,outliers,posts,edges,line_points,edge0_d,edge0_phi,post0_d,post0_h,post0_colour,post0_side
// time_us is the stamp of Motion's sensor reading the cycle used (the simulation's clock in the
// simulator, so rows line up with its ground truth); frame is 1 when a camera frame was used;
// mode 0 Kalman, 1 particle filter; updates and outliers are running totals; posts, edges and
// line_points what vision gave this frame (-1 without a frame).
#pragma once

#include <fstream>
#include <string>

#include "perception/localisation/LocalisationTypes.hpp"
#include "perception/vision/VisionTypes.hpp"

namespace loc {

inline constexpr const char* LOG_HEADER =
    "time_us,frame,x_mm,y_mm,theta_rad,var_xx,var_xy,var_yy,var_tt,mode,converged,kidnap,particles,"
    "ball_valid,ball_x,ball_y,ball_vx,ball_vy,ballrr_x,ballrr_y,ball_seen_us,obstacles,updates,outliers,posts,edges,"
    "line_points,edge0_d,edge0_phi,post0_d,post0_h,post0_colour,post0_side";

class LocalisationLog {
 public:
  // Appends (a module rebuilt after a crash carries on in the same file); throws
  // std::runtime_error naming the file if it cannot be opened.
  explicit LocalisationLog(const std::string& path);
  void write(std::int64_t timeUs, const vision::VisionFrame* frame, const LocalisationState& s);

 private:
  std::ofstream out_;
};

}  // namespace loc
