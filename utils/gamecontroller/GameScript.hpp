// Game scripts for gc_sender: a text file, one command per line, '#' starts a comment.
//
//   teams 19 1              the two team numbers (first blue, second red); before any use
//   players 3               players per team
//   at 5 state READY        'at <s>' sets the script clock (seconds from the start, never back)
//   wait 2.5                advances the script clock
//   state INITIAL|READY|SET|PLAYING|FINISHED|STANDBY
//   secondary NORMAL|PENALTYSHOOT|OVERTIME|TIMEOUT
//   setplay NONE|GOAL_KICK|PUSHING_FREE_KICK|CORNER_KICK|KICK_IN|PENALTY_KICK [<team>]
//   kickoff <team>|DROPBALL
//   goal <team>             one more goal
//   score <team> <n>
//   half first|second
//   secs <n>                seconds remaining in the half (the clock runs while PLAYING)
//   secondarytime <n>
//   penalise <team> <player> <penalty> [<secs>]   a number, or a PENALTY_* name of the
//                                                 version played (names differ: v7's
//                                                 REQUEST_FOR_PICKUP is 8, v18's 7); no secs:
//                                                 until unpenalised
//   unpenalise <team> <player>
//   colour <team> <colour>  BLUE, RED, YELLOW, BLACK, WHITE, GREEN, ORANGE, PURPLE, BROWN, GRAY
//   goalkeeper <team> <player>
//   end                     the script, and the sender, stop here
// Every error names the file and line.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "GameModel.hpp"

namespace gcsim {

struct ScriptCommand {
  enum Kind {
    Teams, Players, State, Secondary, SetPlayCmd, Kickoff, Goal, Score, Half, Secs,
    SecondaryTime, Penalise, Unpenalise, Colour, Goalkeeper, End
  };
  Kind kind = End;
  int team = 0;      // team number (Teams: the first)
  int team2 = 0;     // Teams: the second
  int player = 0;
  int number = 0;    // Players, Score, Secs, SecondaryTime, Penalise: the penalty code
  std::string penalty;  // Penalise: the penalty name as written (number -1 until resolved)
  double seconds = 0;  // Penalise: its duration (0: until unpenalised)
  bool flag = false;   // Half: first; Kickoff: drop ball; SetPlay: has a team
  gc::GameState state = gc::GameState::Initial;
  gc::GamePhase phase = gc::GamePhase::Normal;
  gc::SetPlay setPlay = gc::SetPlay::None;
  gc::TeamColour colour = gc::TeamColour::Blue;
  std::string text;  // the line as written, for the sender's log
};

struct ScriptEvent {
  double atS = 0;
  int line = 0;
  ScriptCommand command;
};

struct GameScript {
  std::string source;               // the file name, for messages
  std::vector<ScriptEvent> events;  // in time order
};

class ScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws ScriptError("<source>:<line>: <what is wrong>").
GameScript parseGameScript(std::string_view text, const std::string& source);
GameScript loadGameScript(const std::string& path);

// Turns penalty names into the codes of protocol `version`; throws ScriptError naming the line
// of a name that version does not have. Needed before apply() when a script names penalties.
void resolvePenalties(GameScript& script, int version);
// The code of a penalty name ("REQUEST_FOR_PICKUP", ...) in a protocol version; -1 if it has none.
int penaltyCode(std::string_view name, int version);

// Applies one command to the game (commands were validated by the parser and resolved).
void apply(const ScriptCommand& c, GameModel& game);

}  // namespace gcsim
