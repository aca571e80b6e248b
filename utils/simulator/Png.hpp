// Writes an RGB image as PNG (libpng), for looking at what the simulated cameras see.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sim {

// rgb: width*height*3 bytes, top row first. Throws std::runtime_error naming the file.
void writePng(const std::string& path, const std::vector<std::uint8_t>& rgb, int width, int height);

}  // namespace sim
