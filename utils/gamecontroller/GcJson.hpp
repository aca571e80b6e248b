// JSON renderings of GameController packets for gc_listener and gc_sender: every field the
// layout defines, named as in RoboCupGameControlData.h.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gamecontroller/GameControlV18.hpp"
#include "gamecontroller/GameControlV7.hpp"
#include "gamecontroller/GameInfo.hpp"

namespace gcjson {

// nlohmann's JSON (the project's one JSON library), keeping keys in the order they are added
// (the tools print fields in the layout's order) and numbers as float: the packets' reals are
// floats, printed as the shortest text that reads back the same float.
using Json = nlohmann::basic_json<nlohmann::ordered_map, std::vector, std::string, bool, std::int64_t,
                                  std::uint64_t, float>;

// One line of compact JSON; bytes that are not UTF-8 are replaced, never thrown on.
std::string dump(const Json& j);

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
// with a team), `"return":{...}` for an "RGrt" packet, or `"rejected":"<reason>"`, as an object
// whose fields callers append after their own (time, source).
Json describeDatagram(std::span<const std::uint8_t> bytes, const DecodeOptions& o);

}  // namespace gcjson
