#include "perception/localisation/LocalisationLog.hpp"

#include <stdexcept>

namespace loc {

LocalisationLog::LocalisationLog(const std::string& path) : out_(path, std::ios::app) {
  if (!out_) throw std::runtime_error("localisation.logfile: cannot write '" + path + "'");
  out_.seekp(0, std::ios::end);
  if (out_.tellp() == 0) out_ << LOG_HEADER << '\n';
}

void LocalisationLog::write(std::int64_t timeUs, const vision::VisionFrame* frame, const LocalisationState& s) {
  const auto& v = s.pose.var;
  out_ << timeUs << ',' << (frame ? 1 : 0) << ',' << s.pose.x << ',' << s.pose.y << ',' << s.pose.theta << ','
       << v[0] << ',' << v[1] << ',' << v[4] << ',' << v[8] << ',' << static_cast<int>(s.mode) << ','
       << (s.converged ? 1 : 0) << ',' << s.kidnapFactor << ',' << s.particles << ',' << (s.ballEgo.valid ? 1 : 0)
       << ',' << s.ballEgo.x << ',' << s.ballEgo.y << ',' << s.ballEgo.vx << ',' << s.ballEgo.vy << ','
       << s.ballRr.x << ',' << s.ballRr.y << ',' << s.ballEgo.seenUs << ',' << s.numObstacles << ',' << s.updates << ','
       << s.outliers << ',' << (frame ? frame->numPosts : -1) << ',' << (frame ? frame->numEdges : -1) << ','
       << (frame ? frame->numLinePoints : -1) << ',';
  // The first edge and post as vision gave them (mm, rad; colour and side as their enum values).
  if (frame && frame->numEdges > 0 && frame->edges[0].groundValid)
    out_ << frame->edges[0].rr.distance << ',' << frame->edges[0].rr.heading << ',';
  else
    out_ << ",,";
  if (frame && frame->numPosts > 0)
    out_ << frame->posts[0].rr.distance << ',' << frame->posts[0].rr.heading << ','
         << static_cast<int>(frame->posts[0].colour) << ',' << static_cast<int>(frame->posts[0].side) << '\n';
  else
    out_ << ",,,\n";
}

}  // namespace loc
