// From a decoded packet to our team's view of the game (GameInfo). Pure functions: the
// receiver module, the listener and the fuzz targets all call these.
#pragma once

#include <cstdint>
#include <span>

#include "gamecontroller/GameControlV18.hpp"
#include "gamecontroller/GameControlV7.hpp"
#include "gamecontroller/GameInfo.hpp"
#include "gamecontroller/Parsed.hpp"

namespace gc {

using ParsedGame = Parsed<GameInfo, Rejection>;

// NotOurTeam when neither TeamInfo carries ourTeam. ourPlayer is 1-based; a player number
// beyond the version's array reads as "not penalised" (the config check prevents it).
ParsedGame interpret(const v7::ControlData& d, std::uint8_t ourTeam, std::uint8_t ourPlayer);
ParsedGame interpret(const v18::ControlData& d, std::uint8_t ourTeam, std::uint8_t ourPlayer);

// Decode with the given protocol version (7 or 18), then interpret.
ParsedGame parseGamePacket(int version, std::span<const std::uint8_t> bytes, std::uint8_t ourTeam,
                           std::uint8_t ourPlayer);

// The version a packet claims to be (for the listener's --version auto): 7, 18, or 0 if the
// header is not "RGme" or the version field is neither.
int sniffVersion(std::span<const std::uint8_t> bytes);

}  // namespace gc
