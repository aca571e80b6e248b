// §4.12 field-line edge points straight from the region builder: the start and end of every
// run in a field-line region (saliency accuracy, which the report found good enough), at most
// 40 spread evenly over all line runs, projected to the ground robot-relatively.
#pragma once

#include "perception/kinematics/CameraGeometry.hpp"
#include "perception/vision/RegionBuilder.hpp"
#include "perception/vision/VisionTypes.hpp"

namespace vision {

void detectFieldLines(const RegionResult& regions, const kinematics::CameraGeometry& g,
                      VisionFrame& out);

}  // namespace vision
