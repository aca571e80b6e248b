// Drawing for the vision tools (OpenCV; never linked into the pipeline).
#pragma once

#include <opencv2/core.hpp>

#include "perception/vision/Colour.hpp"
#include "perception/vision/YuvImage.hpp"

namespace vision::tools {

// The frame as BGR at camera resolution (a half-height frame's rows are repeated), so that
// image coordinates in the picture are the pipeline's camera coordinates.
cv::Mat toBgr(const YuvImage& im);

// A display colour per class (unclassified: light blue, as in the report's screenshots).
cv::Scalar displayColour(Colour c);

}  // namespace vision::tools
