#include "block/BlockNames.hpp"

#include <stdexcept>

namespace agentblock {

void checkName(std::string_view what, const std::string& name) {
  // sem_open() prefixes "sem." to the name inside /dev/shm, so stay well below NAME_MAX (255).
  auto bad = [&](const char* why) {
    throw std::invalid_argument(std::string(what) + " '" + name + "' " + why);
  };
  if (name.size() < 2) bad("is too short: it needs a leading '/' and at least one character");
  if (name.size() > 250) bad("is longer than 250 characters");
  if (name[0] != '/') bad("must start with '/'");
  if (name.find('/', 1) != std::string::npos) bad("may contain '/' only as its first character");
  if (name.find('\0') != std::string::npos) bad("contains a NUL character");
}

}  // namespace agentblock
