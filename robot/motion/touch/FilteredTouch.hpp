// A Touch decorator (§6.3.2) that passes everything through except the sonar, which it filters
// as the 2010 team's second filter did (§6.16): keep the last 10 readings of each side; an
// obstacle is there when 8 of them are nearer than 60 cm. (Both numbers were hand-tuned at the
// competition and never validated, the report says; they are options here.)
//
// What the filtered frame holds, per side:
//   echo 0   obstacle: the median of the near readings in the window (m); none: MAX_RANGE
//   echo 1-9 passed through unchanged
// The sonar measures every 100 ms (§6.15), i.e. every 10th DCM cycle, so one reading is sampled
// per period (by frame sequence, so skipped frames do not stretch the window). The stuck-sensor
// value (0.02 m, §6.15) and NaN are not readings: they count as "not near".
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "motion/touch/Touch.hpp"
#include "utils/ProgramOptionsFwd.hpp"

struct SonarFilterConfig {
  int window = 10;               // readings kept per side (§6.16)
  int needed = 8;                // near readings that make an obstacle (§6.16)
  float nearMetres = 0.60f;      // "less than 60cm" (§6.16)
  int samplePeriodCycles = 10;   // sonar period 100 ms / DCM cycle 10 ms (§6.15)
};

// Keys touch.sonar_window, touch.sonar_needed, touch.sonar_near_m, touch.sonar_period_cycles.
void addSonarFilterOptions(boost::program_options::options_description& desc);
SonarFilterConfig sonarFilterConfig(const boost::program_options::variables_map& vm);
void validate(const SonarFilterConfig& c);  // throws std::invalid_argument naming the key

class FilteredTouch final : public Touch {
 public:
  FilteredTouch(std::unique_ptr<Touch> child, SonarFilterConfig config = {});
  TouchFrame read() override;

 private:
  struct Side {
    std::vector<float> readings;  // ring of the last `window` samples
    std::size_t next = 0;
  };
  float filter(Side& side) const;

  std::unique_ptr<Touch> child_;
  SonarFilterConfig config_;
  std::array<Side, 2> sides_;
  std::uint64_t nextSample_ = 0;
  float filtered_[2];
};
