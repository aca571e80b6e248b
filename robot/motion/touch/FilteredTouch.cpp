#include "motion/touch/FilteredTouch.hpp"

#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <stdexcept>

namespace po = boost::program_options;

void validate(const SonarFilterConfig& c) {
  if (c.window < 1 || c.window > 64) throw std::invalid_argument("touch.sonar_window must be in 1..64, not " + std::to_string(c.window));
  if (c.needed < 1 || c.needed > c.window)
    throw std::invalid_argument("touch.sonar_needed must be in 1..touch.sonar_window (" +
                                std::to_string(c.window) + "), not " + std::to_string(c.needed));
  if (!(c.nearMetres > body::Sonar::ERROR_VALUE && c.nearMetres <= body::Sonar::MAX_RANGE))
    throw std::invalid_argument("touch.sonar_near_m must be in (0.02, 2.54] m");
  if (c.samplePeriodCycles < 1) throw std::invalid_argument("touch.sonar_period_cycles must be at least 1");
}

void addSonarFilterOptions(po::options_description& desc) {
  const SonarFilterConfig d;
  desc.add_options()
      ("touch.sonar_window", po::value<int>()->default_value(d.window), "sonar readings kept per side (report: 10)")
      ("touch.sonar_needed", po::value<int>()->default_value(d.needed),
       "near readings in the window that make an obstacle (report: 8)")
      ("touch.sonar_near_m", po::value<float>()->default_value(d.nearMetres), "near means closer than this (m, report: 0.6)")
      ("touch.sonar_period_cycles", po::value<int>()->default_value(d.samplePeriodCycles),
       "DCM cycles per sonar reading (100 ms / 10 ms)");
}

SonarFilterConfig sonarFilterConfig(const po::variables_map& vm) {
  SonarFilterConfig c;
  if (vm.count("touch.sonar_window")) c.window = vm["touch.sonar_window"].as<int>();
  if (vm.count("touch.sonar_needed")) c.needed = vm["touch.sonar_needed"].as<int>();
  if (vm.count("touch.sonar_near_m")) c.nearMetres = vm["touch.sonar_near_m"].as<float>();
  if (vm.count("touch.sonar_period_cycles")) c.samplePeriodCycles = vm["touch.sonar_period_cycles"].as<int>();
  validate(c);
  return c;
}

FilteredTouch::FilteredTouch(std::unique_ptr<Touch> child, SonarFilterConfig config)
    : child_(std::move(child)), config_(config), filtered_{body::Sonar::MAX_RANGE, body::Sonar::MAX_RANGE} {
  if (!child_) throw std::invalid_argument("FilteredTouch needs a Touch to decorate");
  validate(config_);
  for (Side& s : sides_) s.readings.reserve(static_cast<std::size_t>(config_.window));
}

float FilteredTouch::filter(Side& side) const {
  std::array<float, 64> near{};
  std::size_t n = 0;
  for (float r : side.readings) {
    const bool valid = std::isfinite(r) && r > body::Sonar::ERROR_VALUE + 1e-3f;
    if (valid && r < config_.nearMetres && n < near.size()) near[n++] = r;
  }
  if (static_cast<int>(n) < config_.needed) return body::Sonar::MAX_RANGE;
  std::sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(n));
  return n % 2 ? near[n / 2] : 0.5f * (near[n / 2 - 1] + near[n / 2]);
}

TouchFrame FilteredTouch::read() {
  TouchFrame f = child_->read();
  if (f.sequence >= nextSample_) {
    nextSample_ = f.sequence + static_cast<std::uint64_t>(config_.samplePeriodCycles);
    for (std::size_t side = 0; side < 2; ++side) {
      Side& s = sides_[side];
      const float r = f.sensors.sonar[body::Sonar::index(static_cast<body::Sonar::Side>(side), 0)];
      if (static_cast<int>(s.readings.size()) < config_.window) {
        s.readings.push_back(r);
      } else {
        s.readings[s.next] = r;
        s.next = (s.next + 1) % s.readings.size();
      }
      filtered_[side] = filter(s);
    }
  }
  f.sensors.sonar[body::Sonar::index(body::Sonar::Left, 0)] = filtered_[0];
  f.sensors.sonar[body::Sonar::index(body::Sonar::Right, 0)] = filtered_[1];
  return f;
}
