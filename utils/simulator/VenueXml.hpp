// The hall around the field (issue 16, VenueConfig): the real frames of
// ../shared/data/bhuman2009 show walls, windows, boards, tables and people beyond the carpet, lit
// unevenly from the ceiling; the simulator's default world is a field in a black void, where a
// colour class can only be wrong on the field itself. With venue.enabled the world gets a hall,
// laid out from venue.seed: the same seed always gives the same hall.
//
// All of it is visual only (contype 0, geom group GROUP_VENUE): robots and the ball never touch
// it, and the sonar's rays (which look at the field's groups) do not see it.
#pragma once

#include <string>

#include "SimConfig.hpp"

namespace sim {

// <asset> entries the hall's geoms use (empty when the venue is off).
std::string venueMaterialsXml(const SimConfig& config);

// <worldbody> content: a static body named "venue" holding the walls with their windows, the
// boards round the carpet, tables, people and the ceiling lamps (empty when the venue is off).
std::string venueXml(const SimConfig& config);

}  // namespace sim
