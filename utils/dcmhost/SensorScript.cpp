#include "SensorScript.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include "utils/ReadFile.hpp"

namespace dcmhost {

namespace {
float* sensorSlot(SensorValues& s, std::size_t i) { return &s.sensors[i]; }
float* angleSlot(SensorValues& s, std::size_t i) { return &s.jointAngles[i]; }
float* temperatureSlot(SensorValues& s, std::size_t i) { return &s.jointTemperatures[i]; }
float* currentSlot(SensorValues& s, std::size_t i) { return &s.jointCurrents[i]; }
float* sonarSlot(SensorValues& s, std::size_t i) { return &s.sonar[i]; }

using SlotFn = float* (*)(SensorValues&, std::size_t);

bool resolve(const std::string& key, SlotFn& fn, std::size_t& index) {
  for (std::size_t i = 0; i < body::Sensors::NUM; ++i)
    if (body::Sensors::names[i] == key) {
      fn = sensorSlot;
      index = i;
      return true;
    }
  const auto dot = key.find('.');
  if (dot == std::string::npos) return false;
  const std::string kind = key.substr(0, dot), rest = key.substr(dot + 1);
  if (kind == "angle" || kind == "temperature" || kind == "current") {
    const auto j = body::Joints::fromName(rest);
    if (!j) return false;
    fn = kind == "angle" ? angleSlot : kind == "temperature" ? temperatureSlot : currentSlot;
    index = *j;
    return true;
  }
  if (kind == "sonar") {
    for (auto side : {body::Sonar::Left, body::Sonar::Right}) {
      const std::string prefix = side == body::Sonar::Left ? "Left" : "Right";
      if (rest.rfind(prefix, 0) != 0) continue;
      const std::string n = rest.substr(prefix.size());
      if (n.size() == 1 && n[0] >= '0' && n[0] <= '9') {
        fn = sonarSlot;
        index = body::Sonar::index(side, static_cast<std::size_t>(n[0] - '0'));
        return true;
      }
    }
  }
  return false;
}
}  // namespace

SensorScript SensorScript::parse(std::istream& in, const std::string& source) {
  SensorScript script;
  std::string line;
  for (int lineNo = 1; std::getline(in, line); ++lineNo) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string x; words >> x;) w.push_back(x);
    if (w.empty()) continue;
    auto fail = [&](const std::string& why) {
      throw std::runtime_error(source + ":" + std::to_string(lineNo) + ": " + why);
    };
    if (w.size() != 3 && w.size() != 5)
      fail("expected '<cycle> <key> <value> [ramp <cycles>]', got " + std::to_string(w.size()) + " words");
    auto number = [&](const std::string& text, const char* what) {
      std::size_t used = 0;
      double v = 0;
      try {
        v = std::stod(text, &used);
      } catch (...) {
        used = 0;
      }
      if (used != text.size() || !std::isfinite(v)) fail(std::string("bad ") + what + " '" + text + "'");
      return v;
    };
    auto count = [&](const std::string& text, const char* what) {
      const double v = number(text, what);
      if (v < 0 || v != std::floor(v) || v > 1e12) fail(std::string(what) + " must be a whole number >= 0, not '" + text + "'");
      return static_cast<std::uint64_t>(v);
    };
    Step s{};
    s.cycle = count(w[0], "cycle");
    if (!resolve(w[1], s.slot, s.index))
      fail("unknown key '" + w[1] +
           "' (expected a sensor name such as ChestBoardButton, angle.<Joint>, temperature.<Joint>, "
           "current.<Joint> or sonar.Left0..Right9)");
    s.value = static_cast<float>(number(w[2], "value"));
    if (w.size() == 5) {
      if (w[3] != "ramp") fail("expected 'ramp' after the value, got '" + w[3] + "'");
      s.rampCycles = count(w[4], "ramp length");
      if (s.rampCycles == 0) fail("a ramp needs at least 1 cycle");
    }
    script.steps_.push_back(s);
  }
  std::stable_sort(script.steps_.begin(), script.steps_.end(),
                   [](const Step& a, const Step& b) { return a.cycle < b.cycle; });
  return script;
}

SensorScript SensorScript::load(const std::string& path) {
  std::istringstream f = rsfile::openFile(path, rsfile::kConfigMaxBytes, "sensor script");
  return parse(f, path);
}

void SensorScript::apply(std::uint64_t cycle, SensorValues& s) {
  for (Step& st : steps_) {
    if (cycle < st.cycle) break;
    float* slot = st.slot(s, st.index);
    if (st.rampCycles == 0) {
      if (cycle == st.cycle) *slot = st.value;
      continue;
    }
    if (cycle == st.cycle) st.from = *slot;
    const std::uint64_t k = cycle - st.cycle;
    if (k <= st.rampCycles)
      *slot = st.from + (st.value - st.from) * static_cast<float>(k) / static_cast<float>(st.rampCycles);
  }
}

std::uint64_t SensorScript::lastCycle() const {
  std::uint64_t last = 0;
  for (const Step& s : steps_) last = std::max(last, s.cycle + s.rampCycles);
  return last;
}

}  // namespace dcmhost
