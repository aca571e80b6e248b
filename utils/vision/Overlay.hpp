// Drawing for the vision tools (OpenCV; never linked into the pipeline).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "perception/vision/Colour.hpp"
#include "perception/vision/YuvImage.hpp"

namespace vision::tools {

// The frame as BGR at camera resolution (a half-height frame's rows are repeated), so that
// image coordinates in the picture are the pipeline's camera coordinates.
cv::Mat toBgr(const YuvImage& im);

// A display colour per class (unclassified: light blue, as in the report's screenshots).
cv::Scalar displayColour(Colour c);

// Contact sheets, for a first look at many frames or crops at once: `tiles` (all of the first
// one's size) `columns` by `rows` a sheet, in order, written as <prefix>0.png, <prefix>1.png, ...
void writeContactSheets(const std::vector<cv::Mat>& tiles, int columns, int rows, const std::string& prefix);

}  // namespace vision::tools
