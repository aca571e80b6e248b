#include "GroundTruth.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>
#include "utils/ReadFile.hpp"

namespace sim {

const ObjectTruth* GroundTruthFrame::find(const std::string& object) const& {
  for (const ObjectTruth& o : objects)
    if (o.object == object) return &o;
  return nullptr;
}

const ObjectTruth& GroundTruthFrame::at(const std::string& object) const& {
  if (const ObjectTruth* o = find(object)) return *o;
  throw GroundTruthError("ground truth at " + std::to_string(timeUs) + " us has no object '" + object + "'");
}

ObjectTruth GroundTruthFrame::at(const std::string& object) const&& {
  // A copy: the caller's frame is a temporary and ends with its statement.
  return static_cast<const GroundTruthFrame&>(*this).at(object);
}

GroundTruthWriter::GroundTruthWriter(const std::string& path, std::optional<std::int64_t> dcmOffsetUs)
    : path_(path), out_(path) {
  if (!out_) throw std::runtime_error(path + ": cannot write ground truth: " + std::strerror(errno));
  out_ << "# runswift simulator ground truth, format version 1 (utils/simulator/GroundTruth.hpp)\n"
       << "# field frame: mm, rad, x towards the yellow goal; one row per object per 10 ms cycle\n";
  if (dcmOffsetUs)
    out_ << "# dcm_offset_us=" << *dcmOffsetUs << " (runswift's DCM-clock stamps = time_us + this)\n";
  out_ << GROUND_TRUTH_HEADER << '\n';
}

void GroundTruthWriter::write(const GroundTruthFrame& f) {
  char buf[256];
  for (const ObjectTruth& o : f.objects) {
    std::snprintf(buf, sizeof buf, "%lld,%s,%.2f,%.2f,%.2f,%.5f,%.1f,%.1f,%d\n", static_cast<long long>(f.timeUs),
                  o.object.c_str(), o.x, o.y, o.z, o.heading, o.vx, o.vy, o.fallen ? 1 : 0);
    out_ << buf;
  }
  if (!out_) throw std::runtime_error(path_ + ": write failed");
}

void GroundTruthWriter::flush() { out_.flush(); }

std::optional<std::int64_t> readDcmOffsetUs(const std::string& path) {
  std::istringstream in;
  try {
    in = rsfile::openFile(path, 1u << 30, "ground truth");
  } catch (const rsfile::FileError& e) {
    throw GroundTruthError(e.what());
  }
  const std::string key = "# dcm_offset_us=";
  for (std::string line; std::getline(in, line) && (line.empty() || line[0] == '#');) {
    if (line.rfind(key, 0) != 0) continue;
    try {
      return std::stoll(line.substr(key.size()));
    } catch (const std::exception&) {
      throw GroundTruthError(path + ": bad dcm_offset_us line '" + line + "'");
    }
  }
  return std::nullopt;
}

std::vector<GroundTruthFrame> readGroundTruth(const std::string& path) {
  std::istringstream in;
  try {
    in = rsfile::openFile(path, 1u << 30, "ground truth");  // a long run's CSV is large
  } catch (const rsfile::FileError& e) {
    throw GroundTruthError(e.what());
  }
  std::vector<GroundTruthFrame> frames;
  std::string line;
  int lineNo = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineNo;
    const std::string where = path + ":" + std::to_string(lineNo);
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line != GROUND_TRUTH_HEADER)
        throw GroundTruthError(where + ": expected the header '" + std::string(GROUND_TRUTH_HEADER) + "'");
      header = true;
      continue;
    }
    std::vector<std::string> fields;
    std::stringstream s(line);
    std::string field;
    while (std::getline(s, field, ',')) fields.push_back(field);
    if (fields.size() != 9)
      throw GroundTruthError(where + ": expected 9 comma-separated fields, found " + std::to_string(fields.size()));
    ObjectTruth o;
    long long t = 0;
    int fallen = 0;
    try {
      std::size_t used = 0;
      t = std::stoll(fields[0], &used);
      if (used != fields[0].size()) throw std::invalid_argument("time");
      o.object = fields[1];
      double* dst[] = {&o.x, &o.y, &o.z, &o.heading, &o.vx, &o.vy};
      for (int i = 0; i < 6; ++i) {
        *dst[i] = std::stod(fields[2 + i], &used);
        if (used != fields[2 + i].size()) throw std::invalid_argument("number");
      }
      fallen = std::stoi(fields[8], &used);
      if (used != fields[8].size() || (fallen != 0 && fallen != 1)) throw std::invalid_argument("fallen");
    } catch (const std::exception&) {
      throw GroundTruthError(where + ": malformed row '" + line + "'");
    }
    if (o.object.empty()) throw GroundTruthError(where + ": empty object name");
    o.fallen = fallen == 1;
    if (frames.empty() || frames.back().timeUs != t) {
      if (!frames.empty() && t < frames.back().timeUs)
        throw GroundTruthError(where + ": time goes backwards");
      frames.push_back({t, {}});
    }
    frames.back().objects.push_back(o);
  }
  if (!header) throw GroundTruthError(path + ": no header line");
  return frames;
}

}  // namespace sim
