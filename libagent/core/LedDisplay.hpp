// What libagent shows on the LEDs (§3.1.1, digest §1.3.2), on top of what runswift asks for:
//   ears   the battery, one lit segment per 10% of charge (both ears, segment 0 first);
//   chest  overridden whenever libagent, not runswift, controls motion:
//            NoContact  solid red          (no runswift in control)
//            SafetySit  red blinking 2 Hz  (lost contact: sitting down, relaxing)
//            Limp       green blinking 1 Hz ([C] "blinks green when limp but still in contact")
//   eyes   the top segment (0 deg) of both eyes red when only the head is limp.
// runswift's ActionCommand::LED (on/off per RGB channel, §6.3.1) becomes DCM intensities 0/1.
#pragma once

#include <array>
#include <cstdint>

#include "core/AgentStatus.hpp"
#include "types/ActionCommand.hpp"
#include "types/body.hpp"

namespace libagent {

using LedArray = std::array<float, body::LEDs::NUM>;

// runswift's LED command as DCM intensities (ears included; showBattery() replaces them).
void fromCommand(const ActionCommand::LED& leds, LedArray& out);

// Lit segments for a charge in 0..1 (nearest 10%; NaN shows none).
int batterySegments(float charge);
void showBattery(float charge, LedArray& out);
void showMode(AgentMode mode, std::uint64_t cycle, LedArray& out);
void showHeadLimp(LedArray& out);

}  // namespace libagent
