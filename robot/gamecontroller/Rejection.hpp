// Why a GameController packet was dropped (issue 8: "anything else is counted and dropped,
// never parsed"). One counter per reason lives in GameInfo for Off-Nao and the tests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace gc {

enum class Rejection : std::uint8_t {
  TooShort,             // fewer bytes than the version's layout
  TooLong,              // more bytes than the version's layout
  WrongHeader,          // not "RGme" (or "RGrt" for a return packet)
  WrongVersion,         // another protocol version than the one configured
  BadValue,             // a field outside the values the version defines (e.g. state 9)
  NotOurTeam,           // neither TeamInfo carries our team number
  OtherGameController,  // valid, but from a second GameController while we are latched on one
  OffHost,              // from outside this machine while network.field is off (a workstation)
  NotAccepted,          // from outside gamecontroller.accept (a venue's GameController subnet)
  kCount
};

inline constexpr std::size_t kRejectionCount = static_cast<std::size_t>(Rejection::kCount);

// snake_case names, as the listener prints them.
constexpr std::string_view name(Rejection r) {
  switch (r) {
    case Rejection::TooShort: return "too_short";
    case Rejection::TooLong: return "too_long";
    case Rejection::WrongHeader: return "wrong_header";
    case Rejection::WrongVersion: return "wrong_version";
    case Rejection::BadValue: return "bad_value";
    case Rejection::NotOurTeam: return "not_our_team";
    case Rejection::OtherGameController: return "other_gamecontroller";
    case Rejection::OffHost: return "off_host";
    case Rejection::NotAccepted: return "not_accepted";
    case Rejection::kCount: break;
  }
  return "unknown";
}

}  // namespace gc
