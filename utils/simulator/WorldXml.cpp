#include "WorldXml.hpp"

#include <sstream>

#include "FieldXml.hpp"
#include "MjcfText.hpp"
#include "VenueXml.hpp"

namespace sim {

using namespace mjcf;

std::string worldXml(const SimConfig& config, const UrdfRobot& nao, const std::vector<Team>& robots) {
  if (robots.empty() || robots.size() > static_cast<std::size_t>(MAX_ROBOTS))
    throw ConfigError("the simulator holds 1 to " + std::to_string(MAX_ROBOTS) + " robots, not " +
                      std::to_string(robots.size()));
  const int n = static_cast<int>(robots.size());
  std::vector<RobotXml> parts;
  for (int i = 0; i < n; ++i) parts.push_back(robotXml(nao, i, robots[i], config));

  const CameraConfig& cam = config.camera;
  std::ostringstream o;
  o << "<mujoco model=\"runswift-spl-field\">\n";
  // The URDF's inertias are used as given; balanceinertia repairs any that break the triangle
  // inequality by rounding.
  o << "  <compiler angle=\"radian\" inertiafromgeom=\"auto\" balanceinertia=\"true\" boundinertia=\"1e-9\"/>\n";
  // One MuJoCo step is a 1/substeps share of the 10 ms DCM cycle (PhysicsConfig says why Euler);
  // elliptic friction cones model the ball's rolling friction well.
  o << "  <option timestep=\"" << num(0.01 / config.physics.substeps) << "\" integrator=\""
    << (config.physics.integrator == "implicit" ? "implicit" : "Euler") << "\""
    << " cone=\"elliptic\" solver=\"Newton\" iterations=\"" << config.physics.solverIterations
    << "\" gravity=\"0 0 -9.81\"/>\n";
  // Room for the constraint rows and contacts: a robot lying on the carpet makes ~100 rows
  // (elliptic contacts, joint limits, friction loss), and a 6-robot match used 336 at most
  // (simworld_bench --physics-profile's figures). MuJoCo's memory grows with njmax squared
  // (its dense matrices and stack): 600 + 500 n took 572 MB and 1.9 s to start for 6 robots.
  // Running out is an error (SimWorld::step10ms), never silently dropped contacts.
  o << "  <size njmax=\"" << maxConstraintRows(n) << "\" nconmax=\"" << maxContacts(n) << "\"/>\n";
  // Extent 1 makes the clip distances below absolute metres.
  o << "  <statistic extent=\"1\" center=\"0 0 0.3\"/>\n";
  o << "  <visual>\n"
    << "    <global offwidth=\"" << cam.width << "\" offheight=\"" << cam.height << "\"/>\n"
    // Shadow maps only for a venue whose lamps cast shadows (each costs a render pass).
    << "    <quality shadowsize=\"" << (config.venue.enabled && config.venue.shadows > 0 ? 1024 : 0) << "\" offsamples=\"" << cam.multisamples << "\" numslices=\"20\" numstacks=\"10\"/>\n"
    << "    <map znear=\"" << num(cam.nearClip) << "\" zfar=\"" << num(cam.farClip) << "\"/>\n"
    // A hall's diffuse light: enough ambient that upright surfaces (posts, bands) keep their colour.
    << "    <headlight ambient=\"0.45 0.45 0.45\" diffuse=\"0.3 0.3 0.3\" specular=\"0 0 0\"/>\n"
    << "  </visual>\n";
  o << "  <asset>\n" << materialsXml(config.colours) << venueMaterialsXml(config) << "  </asset>\n";
  o << "  <worldbody>\n" << fieldXml(config) << ballXml(config);
  for (const RobotXml& r : parts) o << r.body;
  // Last, so the bodies, geoms and lights that collide or move keep their ids and their order.
  o << fieldMarkingsXml(config) << venueXml(config);
  o << "  </worldbody>\n";
  o << "  <actuator>\n";
  for (const RobotXml& r : parts) o << r.actuators;
  o << "  </actuator>\n  <equality>\n";
  for (const RobotXml& r : parts) o << r.equality;
  o << "  </equality>\n  <sensor>\n";
  for (const RobotXml& r : parts) o << r.sensors;
  o << "  </sensor>\n</mujoco>\n";
  return o.str();
}

}  // namespace sim
