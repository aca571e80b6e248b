// simworld: runs the simulated world standalone, every robot holding the STAND pose (§6.3.1),
// and prints what happened. A demo and a tool to look at the world before the DCM glue
// drives it: --png-dir dumps camera frames, --truth writes the ground truth, --dump-xml the
// generated MuJoCo model.
//
//   simworld --robots 2 --seconds 5 --cameras --png-dir /tmp/frames --truth /tmp/truth.csv
#include <boost/program_options.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "Png.hpp"
#include "SimWorld.hpp"
#include "WorldSetup.hpp"
#include "utils/options.hpp"

namespace po = boost::program_options;

int main(int argc, char** argv) {
  po::options_description desc("simworld options");
  desc.add_options()("help,h", "print the options and exit")(
      "config", po::value<std::string>()->default_value(sim::defaultConfigPath()),
      "simulator settings file (INI), applied under the command line")(
      "robots", po::value<int>()->default_value(1), "number of Naos, 1-6 (red then blue, alternating)")(
      "seconds", po::value<double>()->default_value(10), "simulated seconds to run")(
      "cameras", po::bool_switch(), "render both cameras of every robot at camera.fps")(
      "png-dir", po::value<std::string>(), "write robot 0's camera frames as PNG here, one per second")(
      "truth", po::value<std::string>(), "write the ground truth (CSV) to this file")(
      "dump-xml", po::value<std::string>(), "write the generated MuJoCo model to this file")(
      "push", po::value<std::vector<double>>()->multitoken(),
      "T IX IY: at T seconds push robot 0 with impulse (IX, IY) N s")(
      "limp-at", po::value<double>(), "at this many seconds, every joint of robot 0 goes to stiffness 0");
  sim::addSimulatorOptions(desc);
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("simworld", argc, argv, desc, vm)) return *exit;
  try {
    const sim::SimConfig config =
        sim::simulatorConfig(vm, sim::loadSimulatorConfig(vm["config"].as<std::string>()));
    const int n = vm["robots"].as<int>();
    sim::SimWorld world(config, sim::kickOffSetups(n));
    if (vm.count("dump-xml")) {
      std::ofstream(vm["dump-xml"].as<std::string>()) << world.mjcf();
    }
    if (vm.count("truth")) world.recordGroundTruth(vm["truth"].as<std::string>());
    const bool cameras = vm["cameras"].as<bool>();
    std::string pngDir;
    if (vm.count("png-dir")) {
      pngDir = vm["png-dir"].as<std::string>();
      std::filesystem::create_directories(pngDir);
    }
    std::vector<double> push;
    if (vm.count("push")) {
      push = vm["push"].as<std::vector<double>>();
      if (push.size() != 3) throw std::invalid_argument("--push takes three numbers: T IX IY");
    }
    const double limpAt = vm.count("limp-at") ? vm["limp-at"].as<double>() : -1;

    const std::int64_t cycles = std::llround(vm["seconds"].as<double>() * 100);
    sim::FrameClock clock(config.camera.fps);
    std::int64_t frames = 0, nextPng = 0;
    const auto start = std::chrono::steady_clock::now();
    for (std::int64_t c = 0; c < cycles; ++c) {
      const double t = world.timeUs() / 1e6;
      for (int r = 0; r < n; ++r) {
        JointValues stand = sim::standPose(r == 0 && limpAt >= 0 && t >= limpAt ? 0.0f : 1.0f);
        world.command(r, stand);
      }
      if (!push.empty() && std::fabs(t - push[0]) < 0.005) world.push(0, {push[1], push[2], 0});
      world.step10ms();
      if ((cameras || !pngDir.empty()) && clock.due(world.timeUs())) {
        const bool dump = !pngDir.empty() && world.timeUs() >= nextPng;
        for (int r = 0; r < (cameras ? n : 1); ++r)
          for (sim::Camera cam : {sim::Camera::Top, sim::Camera::Bottom}) {
            const sim::YuvFrame f = world.render(r, cam);
            ++frames;
            if (dump && r == 0) {
              const std::string name = pngDir + "/robot0_" + (cam == sim::Camera::Top ? "top_" : "bottom_") +
                                       std::to_string(world.timeUs() / 1000) + "ms.png";
              sim::writePng(name, sim::yuyvToRgb(f), f.width, f.height);
            }
          }
        if (dump) nextPng += 1'000'000;
      }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double simulated = world.timeUs() / 1e6;
    std::cout << "simworld: " << n << " robot(s), " << simulated << " s simulated in " << wall << " s wall ("
              << simulated / wall << "x real time), " << frames << " camera frames\n";
    const sim::GroundTruthFrame truth = world.groundTruth();
    for (const sim::ObjectTruth& o : truth.objects)
      std::cout << "  " << o.object << ": x " << o.x << " mm, y " << o.y << " mm, z " << o.z << " mm, heading "
                << o.heading << " rad" << (o.fallen ? ", FALLEN" : "") << '\n';
    const SensorValues& s = world.sensors(0);
    std::cout << "  robot0 sensors: feet " << s.totalFootWeight() << " kg of " << world.robotMass(0)
              << " kg, acc (" << s.sensors[body::Sensors::InertialAccX] << ", "
              << s.sensors[body::Sensors::InertialAccY] << ", " << s.sensors[body::Sensors::InertialAccZ]
              << ") m/s^2, sonar L " << s.sonar[0] << " R " << s.sonar[body::Sonar::ECHOES] << " m, battery "
              << s.sensors[body::Sensors::BatteryCharge] << '\n';
  } catch (const std::exception& e) {
    std::cerr << "simworld: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
