// libFuzzer target: gc_sender's game script parser and game model. Properties: no crash (every
// bad script is a ScriptError, nothing else); whatever a valid script does, the packets the
// sender encodes from it are accepted by the robot's own decoders of both versions.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "FuzzCheck.hpp"
#include "GameScript.hpp"
#include "gamecontroller/GameControlV18.hpp"
#include "gamecontroller/GameControlV7.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gcsim::GameScript script;
  try {
    script = gcsim::parseGameScript(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz");
  } catch (const gcsim::ScriptError&) {
    return 0;
  }
  for (int version : {7, 18}) {
    gcsim::GameScript resolved = script;
    try {
      gcsim::resolvePenalties(resolved, version);
    } catch (const gcsim::ScriptError&) {
      continue;  // a penalty name of the other version
    }
    gcsim::GameModel game;
    double t = 0;
    for (const auto& e : resolved.events) {
      FUZZ_CHECK(e.atS >= t);
      game.advance(e.atS - t);
      t = e.atS;
      gcsim::apply(e.command, game);
      FUZZ_CHECK(gc::v7::decode(game.encode(7)).ok());
      FUZZ_CHECK(gc::v18::decode(game.encode(18)).ok());
    }
  }
  return 0;
}
