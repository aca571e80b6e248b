// The whole world as one MJCF document: physics options, rendering settings, the field, the
// ball and one to six Naos.
#pragma once

#include <string>
#include <vector>

#include "RobotXml.hpp"
#include "SimConfig.hpp"
#include "Urdf.hpp"

namespace sim {

// Throws ConfigError for a bad robot count, UrdfError for a model lacking what a Nao needs.
std::string worldXml(const SimConfig& config, const UrdfRobot& nao, const std::vector<Team>& robots);

// The model's room for constraint rows (njmax) and contacts (nconmax) with n robots.
constexpr int maxConstraintRows(int n) { return 400 + 250 * n; }
constexpr int maxContacts(int n) { return 100 + 80 * n; }

}  // namespace sim
