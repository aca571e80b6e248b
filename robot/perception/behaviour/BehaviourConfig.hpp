// Behaviour's configuration (keys behaviour.*), defaults in one place: the struct below.
// `addBehaviourOptions` declares every key with its default and help; `behaviourConfig` reads
// them back and checks them, naming the key on error (std::invalid_argument).
#pragma once

#include <string>

#include "utils/ProgramOptionsFwd.hpp"

namespace behaviour {

struct BehaviourConfig {
  // behaviour.path: the folder of Python behaviours watched for changes (§3.3.1; [C] the 2010
  // release's /home/nao/data/behaviours, where nao_sync puts them).
  std::string path = "/home/nao/data/behaviours";
  // behaviour.skill: the top-level skill run each cycle ([C] GameControllerSkill, §7.3);
  // "none" runs no Python and publishes the default.* action instead.
  std::string skill = "GameController";
  // behaviour.maxtickms: a Python tick longer than this is an overrun, reported as a module's.
  double maxTickMs = 10;
  // behaviour.trace: a file the top-level skill writes one line per tick to (its states and the
  // command it chose), for debugging a behaviour after a run; empty: off. Python writes it
  // (bridge.py) and stops at behaviour.tracemaxkb, so a forgotten trace cannot fill the disk.
  std::string trace;
  int traceMaxKb = 20 * 1024;
  // False when the default behaviour.path is absent (a checkout, not a robot): the default.*
  // action runs and runswift says so. An explicit path that is not a folder is an error.
  bool enabled = true;
  std::string note;  // why it is disabled, for the log and stderr
};

void addBehaviourOptions(boost::program_options::options_description& desc);
// Throws std::invalid_argument naming the key (a path that is not a folder, a skill that is
// not a Python name, a tick limit out of range).
BehaviourConfig behaviourConfig(const boost::program_options::variables_map& vm);
// Checks a config built in code (tests, tools); same errors.
void validate(const BehaviourConfig& c);

}  // namespace behaviour
