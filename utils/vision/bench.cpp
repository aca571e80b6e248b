// vision_bench: the pipeline's speed on 640x480 frames made from the real half-height frames by
// doubling their rows, cycled in recording order (never one frame repeated: caches and branch
// predictors would learn it). Prints median and p99 per stage and for the whole frame.
// Under `valgrind --tool=callgrind` run it with --callgrind: fewer passes, and the instruction
// count per frame comes from callgrind's total divided by the frames printed.
// On a shared machine other processes preempt some frames (the p99); the last line also gives
// each frame's best pass, whose median is what the pipeline costs when left alone. --cpu pins
// the benchmark to one core ("on one core": no migrations between passes).
//   vision_bench --frames DIR --table FILE.ctable [--passes N] [--callgrind] [--cpu K]
#include <sched.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "FrameSet.hpp"
#include "ToolOptions.hpp"
#include "perception/vision/Vision.hpp"
#include "utils/options.hpp"

using namespace vision;

namespace po = boost::program_options;

int main(int argc, char** argv) {
  po::options_description desc("vision_bench --frames DIR --table FILE.ctable [options]");
  tools::addFrameOptions(desc);
  desc.add_options()
      ("passes", po::value<int>(), "passes over the frames (default 20, 1 with --callgrind)")
      ("callgrind", "under valgrind --tool=callgrind: one pass")
      ("cpu", po::value<int>(), "pin to this core");
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("vision_bench", argc, argv, desc, vm)) return *exit;
  const bool callgrind = vm.count("callgrind") > 0;
  try {
    const int passes = vm.count("passes") ? vm["passes"].as<int>() : (callgrind ? 1 : 20);
    if (passes < 1) throw std::runtime_error("--passes must be at least 1");
    if (vm.count("cpu")) {
      const int cpu = vm["cpu"].as<int>();
      if (cpu < 0 || cpu >= CPU_SETSIZE) throw std::runtime_error("--cpu " + std::to_string(cpu) + ": no such core");
      cpu_set_t set;
      CPU_ZERO(&set);
      CPU_SET(cpu, &set);
      if (sched_setaffinity(0, sizeof set, &set) != 0)
        throw std::runtime_error("--cpu " + std::to_string(cpu) + ": cannot pin to that core");
    }
    auto table = std::make_shared<const ColourTable>(ColourTable::load(vm["table"].as<std::string>()));
    const auto frames = tools::loadFrameSet(vm["frames"].as<std::string>());
    struct Full {
      std::vector<std::uint8_t> yuyv;
      kinematics::CameraGeometry g;
      YuvImage im;
    };
    std::vector<Full> full;
    full.reserve(frames.size());
    for (const auto& f : frames) {
      if (!f.geometry) continue;
      Full x;
      x.yuyv = f.rowStep == 2 ? tools::doubleRows(f) : f.yuyv;
      x.g = *f.geometry;
      x.im.data = x.yuyv.data();
      x.im.width = f.width;
      x.im.height = f.storedRows * f.rowStep;
      x.im.strideBytes = 2 * f.width;
      x.im.rowStep = 1;
      full.push_back(std::move(x));
      full.back().im.data = full.back().yuyv.data();
    }
    if (full.empty()) throw std::runtime_error("no frames with a camera pose");
    Vision vis(table);
    VisionFrame out;
    std::vector<std::array<std::int64_t, NUM_STAGES + 1>> t;
    t.reserve(full.size() * static_cast<std::size_t>(passes));
    int balls = 0;
    for (int p = 0; p < passes; ++p)
      for (const auto& f : full) {
        StageTimes st;
        const auto t0 = std::chrono::steady_clock::now();
        vis.process(f.im, f.g, out, callgrind ? nullptr : &st);
        const auto t1 = std::chrono::steady_clock::now();
        std::array<std::int64_t, NUM_STAGES + 1> row{};
        for (int s = 0; s < NUM_STAGES; ++s) row[static_cast<std::size_t>(s)] = st.ns[static_cast<std::size_t>(s)];
        row[NUM_STAGES] = std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count();
        t.push_back(row);
        balls += out.ballSeen;
      }
    std::printf("vision_bench: %zu frames x %d passes = %zu frames of %dx%d, in recording order (%d balls)\n",
                full.size(), passes, t.size(), full[0].im.width, full[0].im.height, balls);
    if (callgrind) {
      std::printf("frames processed: %zu (divide callgrind's Ir for Vision::process by this)\n", t.size());
      return 0;
    }
    std::printf("%-16s %10s %10s\n", "stage", "median us", "p99 us");
    for (int s = 0; s <= NUM_STAGES; ++s) {
      std::vector<std::int64_t> v;
      v.reserve(t.size());
      for (const auto& r : t) v.push_back(r[static_cast<std::size_t>(s)]);
      std::sort(v.begin(), v.end());
      std::printf("%-16s %10.2f %10.2f\n", s < NUM_STAGES ? stageNames[static_cast<std::size_t>(s)] : "total",
                  static_cast<double>(v[v.size() / 2]) / 1000.0, static_cast<double>(v[v.size() * 99 / 100]) / 1000.0);
    }
    // Each frame's best pass over the passes, then the median and p99 over the frames.
    std::vector<std::int64_t> best(full.size(), INT64_MAX);
    for (std::size_t i = 0; i < t.size(); ++i) best[i % full.size()] = std::min(best[i % full.size()], t[i][NUM_STAGES]);
    std::sort(best.begin(), best.end());
    std::printf("%-16s %10.2f %10.2f   (each frame's best of %d passes)\n", "total best", static_cast<double>(best[best.size() / 2]) / 1000.0,
                static_cast<double>(best[best.size() * 99 / 100]) / 1000.0, passes);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vision_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
