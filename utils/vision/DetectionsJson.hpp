// A frame's detections as JSON (the `vision` tool's output, the evaluator's input).
#pragma once

#include <nlohmann/json.hpp>

#include "perception/vision/VisionTypes.hpp"

namespace vision::tools {

nlohmann::json toJson(const VisionFrame& f);
const char* sideName(PostSide s);

}  // namespace vision::tools
