#include "utils/options.hpp"

#include "utils/LineTokenizer.hpp"
#include "utils/ReadFile.hpp"
#include "utils/text.hpp"

#include <unistd.h>

#include <algorithm>
#include <boost/program_options/parsers.hpp>
#include <boost/program_options/value_semantic.hpp>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

namespace options {

namespace {

using text::trim;

// Boost's default style lets "--player.num 3" set player.number (allow_guessing): a typo must
// not silently set another key (issue 20), so only whole names are taken.
constexpr int kCommandLineStyle =
    po::command_line_style::default_style & ~po::command_line_style::allow_guessing;

// Stores one value into `vm` with boost's own validation of its type; a failure names where.
void storeOne(po::variables_map& vm, const po::options_description& desc, const std::string& key,
              const std::string& value, const std::string& where) {
  po::parsed_options parsed(&desc);
  po::option opt;
  opt.string_key = key;
  opt.value.push_back(value);
  opt.original_tokens = {key, value};
  parsed.options.push_back(opt);
  try {
    po::store(parsed, vm);
  } catch (const po::error& e) {
    throw Error(where + ": bad value '" + value + "' for '" + key + "': " + e.what());
  }
}

void applyFile(Loaded& out, const po::options_description& desc, const std::string& path,
               const std::set<std::string>& fromCommandLine) {
  std::vector<FileEntry> entries = parseIniFile(path);
  // Within a file the last occurrence of a key wins; po::store keeps the first, so drop
  // earlier duplicates before storing.
  std::map<std::string, std::size_t> last;
  for (std::size_t i = 0; i < entries.size(); ++i) last[entries[i].key] = i;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const FileEntry& e = entries[i];
    const std::string where = path + ":" + std::to_string(e.line);
    if (!desc.find_nothrow(e.key, false))
      throw Error(where + ": unknown option '" + e.key + "' (see --help for the list)");
    if (last[e.key] != i) continue;
    if (fromCommandLine.count(e.key) || out.origin.count(e.key)) continue;  // a higher layer set it
    storeOne(out.values, desc, e.key, e.value, where);
    out.origin[e.key] = where;
  }
}

}  // namespace

std::string Loaded::describe(const std::string& key) const {
  const auto it = origin.find(key);
  return key + " (" + (it == origin.end() ? std::string("default") : "from " + it->second) + ")";
}

void addGeneralOptions(po::options_description& desc) {
  desc.add_options()
      ("help,h", "print every option with its default, then exit")
      ("robot", po::value<std::string>()->default_value(""),
       "robot name: reads <config-dir>/<robot>.cfg (default: the host name)")
      ("config-dir", po::value<std::string>()->default_value(""),
       "directory holding runswift.cfg and <robot>.cfg (default: /home/nao/data, "
       "or $RUNSWIFT_CONFIG_DIR)");
}

std::vector<FileEntry> parseIniFile(const std::string& path) {
  std::string text;
  try {
    text = rsfile::readFile(path, rsfile::kConfigMaxBytes, "config file");
  } catch (const rsfile::FileError& e) {
    throw Error(e.what());
  }
  std::vector<FileEntry> out;
  std::string section;
  // Whole-line comments only: a value may hold '#' or ';'.
  text::LineTokenizer lines(text, path, "#;", text::LineTokenizer::Comments::WholeLine);
  while (lines.next()) {
    const std::string line(lines.line());
    const int lineNo = lines.number();
    const std::string where = lines.where();
    if (line.front() == '[') {
      if (line.back() != ']' || line.size() < 3)
        throw Error(where + ": malformed section header '" + line + "'");
      section = trim(line.substr(1, line.size() - 2));
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      throw Error(where + ": expected key=value, found '" + line + "'");
    const std::string key = trim(line.substr(0, eq));
    if (key.empty()) throw Error(where + ": empty key before '='");
    out.push_back({section.empty() ? key : section + "." + key, trim(line.substr(eq + 1)), lineNo});
  }
  return out;
}

std::string hostName() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "";
  std::string h(buf);
  h = h.substr(0, h.find('.'));
  std::transform(h.begin(), h.end(), h.begin(), [](unsigned char c) { return std::tolower(c); });
  return h;
}

Loaded load(int argc, const char* const argv[], const po::options_description& desc,
            const LoadSettings& settings) {
  Loaded out;
  // 1. The command line: highest layer, stored first (po::store keeps the first value).
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--", 0) == 0) {
      const auto eq = a.find('=');
      const auto alias = settings.aliases.find(a.substr(2, eq == std::string::npos ? eq : eq - 2));
      if (alias != settings.aliases.end())
        a = "--" + alias->second + (eq == std::string::npos ? "" : a.substr(eq));
    }
    args.push_back(a);
  }
  po::parsed_options cmd(&desc);
  try {
    cmd = po::command_line_parser(args).options(desc).style(kCommandLineStyle).run();
  } catch (const po::error& e) {
    throw Error(std::string("command line: ") + e.what());
  }
  std::set<std::string> fromCommandLine;
  for (const po::option& o : cmd.options) {
    if (o.unregistered)
      throw Error("command line: unknown option '" + o.string_key + "' (see --help)");
    fromCommandLine.insert(o.string_key);
  }
  try {
    po::store(cmd, out.values);
  } catch (const po::error& e) {
    throw Error(std::string("command line: ") + e.what());
  }
  for (const std::string& k : fromCommandLine) out.origin[k] = "command line";
  out.helpRequested = out.values.count("help") > 0;

  auto cmdString = [&](const char* key) -> std::string {
    return out.values.count(key) && fromCommandLine.count(key) ? out.values[key].as<std::string>()
                                                                : std::string();
  };
  std::string dir = cmdString("config-dir");
  std::string dirFrom = "--config-dir";
  if (dir.empty() && fromCommandLine.count("config-dir"))
    throw Error("command line: --config-dir is empty");
  if (dir.empty()) {
    dir = settings.configDir;
    dirFrom = "the program's setting";
  }
  if (dir.empty()) {
    const char* env = std::getenv("RUNSWIFT_CONFIG_DIR");
    dir = env && *env ? env : "/home/nao/data";
    dirFrom = env && *env ? "$RUNSWIFT_CONFIG_DIR" : "the default";
  }
  {
    // Given explicitly, a config directory that is not there is a mistake (a typo would
    // otherwise run on the defaults); found by default, it is normal (a checkout) but said.
    std::error_code ec;
    const bool isDir = std::filesystem::is_directory(dir, ec);
    if (!isDir && dirFrom == "--config-dir")
      throw Error("--config-dir " + dir + ": " +
                  (std::filesystem::exists(dir, ec) ? "not a directory" : "no such directory"));
    if (!isDir)
      out.notes.push_back("config directory " + dir + " (" + dirFrom +
                          ") does not exist: running on the defaults and the command line");
  }
  out.configDir = dir;
  out.robotName = cmdString("robot");
  if (out.robotName.empty()) out.robotName = settings.robotName;
  if (out.robotName.empty()) out.robotName = hostName();

  // 2. <robot>.cfg, field.cfg, then runswift.cfg: each sets only what no higher layer has set.
  // field.cfg holds the field network's settings (broadcast address, network.field=true); only
  // the robot has one (image/home/nao/data/field.cfg), so a checkout stays on loopback.
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  if (!out.robotName.empty()) files.push_back((fs::path(dir) / (out.robotName + ".cfg")).string());
  files.push_back((fs::path(dir) / "field.cfg").string());
  files.push_back((fs::path(dir) / "runswift.cfg").string());
  for (const std::string& f : files) {
    std::error_code ec;
    if (!fs::exists(f, ec)) continue;  // absent layers are normal; unreadable ones are errors
    if (!fs::is_regular_file(f, ec)) throw Error(f + ": not a regular file, cannot read it as config");
    applyFile(out, desc, f, fromCommandLine);
    out.filesRead.insert(out.filesRead.begin(), f);
  }

  // 3. Defaults for everything left.
  try {
    po::notify(out.values);
  } catch (const po::error& e) {
    throw Error(std::string("options: ") + e.what());
  }
  return out;
}

long integerOr(const po::variables_map& vm, const std::string& key, long fallback) {
  if (!vm.count(key)) return fallback;
  const boost::any& v = vm[key].value();
  if (const int* i = boost::any_cast<int>(&v)) return *i;
  if (const unsigned* u = boost::any_cast<unsigned>(&v)) return *u;
  if (const long* l = boost::any_cast<long>(&v)) return *l;
  if (const std::string* s = boost::any_cast<std::string>(&v)) {
    std::size_t used = 0;
    try {
      const long n = std::stol(*s, &used);
      if (used == s->size()) return n;
    } catch (const std::exception&) {
    }
    throw std::invalid_argument(key + ": '" + *s + "' is not a number");
  }
  throw std::invalid_argument(key + ": option has an unexpected type");
}

long inRange(long v, long lo, long hi, const std::string& key) {
  if (v < lo || v > hi)
    throw std::invalid_argument(key + ": " + std::to_string(v) + " is outside " + std::to_string(lo) + ".." +
                                std::to_string(hi));
  return v;
}

std::optional<int> parseToolCommandLine(const char* program, int argc, const char* const argv[],
                                        const po::options_description& desc, po::variables_map& vm) {
  try {
    po::store(po::command_line_parser(argc, argv).options(desc).style(kCommandLineStyle).run(), vm);
    // --help before notify: a tool with required options still prints them.
    if (vm.count("help")) {
      std::cout << desc << '\n';
      return 0;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << program << ": " << e.what() << " (see --help)\n";
    return 2;
  }
  return std::nullopt;
}

}  // namespace options
