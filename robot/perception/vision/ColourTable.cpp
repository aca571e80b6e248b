#include "perception/vision/ColourTable.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "utils/ReadFile.hpp"

namespace vision {

namespace {

std::string colourNameLine() {
  std::string s = "colours";
  for (auto n : colourNames) (s += ' ') += n;
  return s;
}

[[noreturn]] void bad(const std::string& where, const std::string& what) {
  throw std::runtime_error("colour table " + where + ": " + what);
}

// Reads one '\n'-terminated line starting at pos; advances pos past it.
std::string takeLine(const std::string& bytes, std::size_t& pos, const std::string& where,
                     int lineNo) {
  const std::size_t nl = bytes.find('\n', pos);
  if (nl == std::string::npos || nl - pos > 4096)
    bad(where, "line " + std::to_string(lineNo) + ": missing or over-long header line");
  std::string line = bytes.substr(pos, nl - pos);
  pos = nl + 1;
  return line;
}

}  // namespace

std::uint64_t fnv1a(const std::uint8_t* data, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t i = 0; i < n; ++i) h = (h ^ data[i]) * 0x100000001b3ull;
  return h;
}

ColourTable::ColourTable() : cells_(SIZE, Unclassified) {}

std::string ColourTable::serialise() const {
  std::vector<std::uint8_t> file(cells_.size());  // the file's (Y, U, V) order
  for (int j = 0; j < SIZE; ++j) file[static_cast<std::size_t>(j)] = cells_[static_cast<std::size_t>(fileIndexToCell(j))];
  char sum[64];
  std::snprintf(sum, sizeof sum, "fnv1a %016llx\n",
                static_cast<unsigned long long>(fnv1a(file.data(), file.size())));
  std::string out = "RSCOLOURTABLE " + std::to_string(FORMAT_VERSION) + "\nbits 6 6 6\n" +
                    colourNameLine() + "\n" + sum;
  out.append(reinterpret_cast<const char*>(file.data()), file.size());
  return out;
}

void ColourTable::save(const std::string& path) const {
  std::ofstream f(path, std::ios::binary);
  const std::string s = serialise();
  f.write(s.data(), static_cast<std::streamsize>(s.size()));
  if (!f) throw std::runtime_error("colour table " + path + ": cannot write");
}

ColourTable ColourTable::parse(const std::string& bytes, const std::string& where) {
  std::size_t pos = 0;
  const std::string magic = takeLine(bytes, pos, where, 1);
  if (magic.rfind("RSCOLOURTABLE ", 0) != 0)
    bad(where, "not a colour table (line 1 must start with \"RSCOLOURTABLE \")");
  if (magic != "RSCOLOURTABLE " + std::to_string(FORMAT_VERSION))
    bad(where, "format version \"" + magic.substr(14) + "\" is not the supported " +
                   std::to_string(FORMAT_VERSION));
  if (takeLine(bytes, pos, where, 2) != "bits 6 6 6")
    bad(where, "line 2: only \"bits 6 6 6\" tables are supported");
  const std::string names = takeLine(bytes, pos, where, 3);
  if (names != colourNameLine())
    bad(where, "line 3: colour classes \"" + names + "\" differ from this build's \"" +
                   colourNameLine() + "\"");
  const std::string sumLine = takeLine(bytes, pos, where, 4);
  unsigned long long sum = 0;
  if (std::sscanf(sumLine.c_str(), "fnv1a %16llx", &sum) != 1)
    bad(where, "line 4: expected \"fnv1a <checksum>\"");
  if (bytes.size() - pos != static_cast<std::size_t>(SIZE))
    bad(where, "expected " + std::to_string(SIZE) + " cell bytes after the header, found " +
                   std::to_string(bytes.size() - pos));
  ColourTable t;
  for (int i = 0; i < SIZE; ++i) {
    const auto c = static_cast<std::uint8_t>(bytes[pos + static_cast<std::size_t>(i)]);
    if (c >= NUM_COLOURS)
      bad(where, "cell " + std::to_string(i) + " holds class " + std::to_string(c) +
                     ", but there are only " + std::to_string(NUM_COLOURS));
    // §4.9: Background marks the robot's own body in the saliency image; it is never
    // trained, and the saliency scan counts only the classes below it.
    if (c == Background)
      bad(where, "cell " + std::to_string(i) + " holds class background, which is never a table class");
    t.cells_[static_cast<std::size_t>(fileIndexToCell(i))] = c;
  }
  if (fnv1a(reinterpret_cast<const std::uint8_t*>(bytes.data() + pos), static_cast<std::size_t>(SIZE)) != sum)
    bad(where, "checksum mismatch: the cells are corrupt");
  return t;
}

ColourTable ColourTable::load(const std::string& path) {
  // A table is 256 KiB; 16 MiB refuses /dev/zero and a wrong file early (issue 20), with
  // SIGTERM still blocked at this point of start-up.
  return parse(rsfile::readFile(path, 16u << 20, "colour table"), path);
}

}  // namespace vision
