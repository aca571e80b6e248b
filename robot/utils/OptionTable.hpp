// Number options kept in a table, the WalkConfig way (report §3.5: every parameter an option):
// one row a parameter of a config struct C - its key, the field it sets, the range it must lie
// in and its help; the default is C's own. addRangeKeys declares a table's options,
// readRangeKeys range-checks each one given and stores it. One copy for the walk's and
// localisation's tables, which each had their own row type and loops.
#pragma once

#include <boost/program_options/options_description.hpp>
#include <boost/program_options/variables_map.hpp>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace options {

template <typename C, typename T>
struct RangeKey {
  const char* name;
  T C::*field;
  T min, max;
  const char* help;
};

template <typename C, typename T, std::size_t N>
void addRangeKeys(boost::program_options::options_description_easy_init& add, const RangeKey<C, T> (&keys)[N],
                  const C& defaults) {
  for (const RangeKey<C, T>& k : keys)
    add(k.name, boost::program_options::value<T>()->default_value(defaults.*(k.field)), k.help);
}

// A value outside its row's range (or not finite) throws std::invalid_argument naming the key.
template <typename C, typename T, std::size_t N>
void readRangeKeys(const boost::program_options::variables_map& vm, const RangeKey<C, T> (&keys)[N], C& out) {
  for (const RangeKey<C, T>& k : keys) {
    if (!vm.count(k.name)) continue;
    const T v = vm[k.name].template as<T>();
    bool bad = v < k.min || v > k.max;
    if constexpr (std::is_floating_point_v<T>) bad = bad || !std::isfinite(v);
    if (bad)
      throw std::invalid_argument(std::string(k.name) + " = " + std::to_string(v) + ": must be within " +
                                  std::to_string(k.min) + " .. " + std::to_string(k.max));
    out.*(k.field) = v;
  }
}

}  // namespace options
