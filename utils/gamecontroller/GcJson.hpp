// JSON renderings of GameController packets for gc_listener and gc_sender: every field the
// layout defines, named as in RoboCupGameControlData.h.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "gamecontroller/GameControlV18.hpp"
#include "gamecontroller/GameControlV7.hpp"
#include "gamecontroller/GameInfo.hpp"

namespace gcjson {

std::string toJson(const gc::v7::ControlData& d);
std::string toJson(const gc::v18::ControlData& d);
std::string toJson(const gc::v7::ReturnData& r);
std::string toJson(const gc::v18::ReturnData& r);
std::string toJson(const gc::GameInfo& g);

struct DecodeOptions {
  int version = 0;                   // 7, 18, or 0: whatever the packet claims
  std::optional<std::uint8_t> team;  // also interpret for this team (rejects other teams)
  std::uint8_t player = 1;
};

// The JSON fields describing one datagram: `"version":7,"packet":{...}` (and `"ours":{...}`
// with a team), `"return":{...}` for an "RGrt" packet, or `"rejected":"<reason>"`. Without a
// leading '{' so callers can prepend the time and source.
std::string describeDatagram(std::span<const std::uint8_t> bytes, const DecodeOptions& o);

}  // namespace gcjson
