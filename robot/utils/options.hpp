// Options (report §3.5): boost::program_options with five layers, later wins:
//   defaults in code  <  runswift.cfg  <  field.cfg  <  <robotname>.cfg  <  command line.
// field.cfg is the field network's (only on a robot: image/home/nao/data/field.cfg).
// Config files are INI: `[section]` then `key=value`, so `[player] number=2` is player.number.
// Every value remembers where it came from, so an error can name the file, line and key.
// An unknown key, a malformed value or an unreadable file throws options::Error; main prints
// it and exits non-zero.
#pragma once

#include <boost/program_options/options_description.hpp>
#include <boost/program_options/variables_map.hpp>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace options {

namespace po = boost::program_options;

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LoadSettings {
  std::string configDir;  // where runswift.cfg and <robot>.cfg live
  std::string robotName;  // empty: the host name
  // Command-line shorthands: {"touch", "motion.touch"} makes `--touch Null` mean
  // `--motion.touch Null`.
  std::map<std::string, std::string> aliases;
};

struct Loaded {
  po::variables_map values;
  std::map<std::string, std::string> origin;  // key -> "file:line", "command line" or absent (default)
  std::vector<std::string> filesRead;         // in the order applied, lowest first
  std::string robotName;
  std::string configDir;           // the directory the files were looked for in
  std::vector<std::string> notes;  // things worth a log line (a config directory that is absent)
  bool helpRequested = false;

  // "player.number (from /home/nao/data/nao1.cfg:3)" for error messages.
  std::string describe(const std::string& key) const;
  template <typename T>
  const T& get(const std::string& key) const { return values[key].as<T>(); }
};

// The options every runswift has regardless of subsystem: help, robot, config-dir.
void addGeneralOptions(po::options_description& desc);

// Parses the command line (argv[0] ignored), finds the config directory and robot name
// (from the command line, else the defaults in `settings`), then applies the files and the
// defaults. `desc` must already hold every option of every subsystem.
Loaded load(int argc, const char* const argv[], const po::options_description& desc,
            const LoadSettings& settings);

// Parses one INI file into (key, value, line); exposed for tests and tools.
struct FileEntry {
  std::string key, value;
  int line = 0;
};
std::vector<FileEntry> parseIniFile(const std::string& path);

// Reading one value in a subsystem's *Config(vm) function. `fallback` when the key is absent
// (a variables_map built without that subsystem's options); std::invalid_argument naming the
// key when its value has another type or lies outside lo..hi.
template <typename T>
T valueOr(const po::variables_map& vm, const std::string& key, T fallback) {
  if (!vm.count(key)) return fallback;
  const T* v = boost::any_cast<T>(&vm[key].value());
  if (!v) throw std::invalid_argument(key + ": option has an unexpected type");
  return *v;
}
// An integer that another subsystem declares (player.team, player.number): int, unsigned, long
// or a numeric string are all accepted.
long integerOr(const po::variables_map& vm, const std::string& key, long fallback);
long inRange(long v, long lo, long hi, const std::string& key);

// The workstation tools' command line (utils/: simulator, dcmhost, benches...): parses argv
// against `desc` into `vm` (notified), `--help` prints `desc`. Returns the exit code the tool
// should end with now - 0 after --help, 2 after a bad command line, which is printed as
// "<program>: <error> (see --help)" - or nullopt to go on.
std::optional<int> parseToolCommandLine(const char* program, int argc, const char* const argv[],
                                        const po::options_description& desc, po::variables_map& vm);

// The host name, lower-cased, up to the first dot (robots are named e.g. "heavy").
std::string hostName();

}  // namespace options
