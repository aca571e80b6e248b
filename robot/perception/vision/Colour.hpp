// §4.8 the colour classes of the 2010 calibration, in the order the colour table and kernel
// files store them (the files also name them, so a reordering here is caught on load).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace vision {

enum Colour : std::uint8_t {
  Unclassified = 0,  // no class won in the kernel (§4.8 "unclassified")
  Green,             // field green
  White,             // field lines and robot shells
  Orange,            // the ball
  Yellow,            // goal yellow
  Blue,              // goal blue and robot blue: §4.8 found them too close to separate
  Red,               // robot red (the pink band)
  Black,             // spare: the field border (§4.10) or a background item
  Background,        // the robot's own body in the saliency image (§4.9); never trained
  NUM_COLOURS
};

// Classes a calibration can teach (everything but Unclassified and Background).
inline constexpr int NUM_TRAINABLE = 7;  // Green..Black

inline constexpr std::array<std::string_view, NUM_COLOURS> colourNames = {
    "unclassified", "green", "white", "orange", "yellow", "blue", "red", "black", "background"};

inline std::optional<Colour> colourFromName(std::string_view name) {
  for (int i = 0; i < NUM_COLOURS; ++i)
    if (colourNames[static_cast<std::size_t>(i)] == name) return static_cast<Colour>(i);
  return std::nullopt;
}

inline bool isRobotColour(Colour c) { return c == Red || c == Blue; }

}  // namespace vision
