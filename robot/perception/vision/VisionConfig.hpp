// Vision's options (§3.5 style: `section.key`, defaults in one place): which Camera seam, the
// device nodes, the colour table file (§4.8) and the camera controls (§4.8, §4.16).
//   [vision]
//   camera=nao                 nao | sim | perfect | replay | none
//                              (perfect: the simulator's ground-truth detections, no pixels)
//   top_device=/dev/video0
//   bottom_device=/dev/video1
//   colour_table=config/vision/bhuman2009.ctable
//   exposure=-1  ...           -1: leave the driver's value
//   camera_controls=           extra "cid:value,..." (cid from V4L2_CID_BASE), as in 2010
//   sim_shm_name=/rs-sim-camera   camera=sim: the simulator's block for this robot
//   [vision.edge] [vision.regions] [vision.robots] [vision.ball] [vision.goals]
//   ransac_iterations=40 ...   every threshold of VisionParams.hpp, its default there
#pragma once

#include <string>

#include "perception/vision/VisionParams.hpp"
#include "perception/vision/camera/CameraSettings.hpp"
#include "utils/ProgramOptionsFwd.hpp"

namespace vision {

struct VisionConfig {
  std::string camera = "nao";
  std::string topDevice = "/dev/video0";
  std::string bottomDevice = "/dev/video1";
  std::string colourTable = "config/vision/bhuman2009.ctable";
  CameraSettings settings;
  // camera=sim (utils/simulator's cameras, SimCamera.hpp): this robot's block, and how long
  // to wait for it or for a frame.
  std::string simShmName = "/rs-sim-camera";
  int simTimeoutMs = 5000;
  VisionParams params{};  // the pipeline's thresholds (vision.edge.*, vision.regions.*, ...)
};

void addVisionOptions(boost::program_options::options_description& desc);
// Throws std::invalid_argument naming the key and the bad value.
VisionConfig visionConfig(const boost::program_options::variables_map& vm);

}  // namespace vision
