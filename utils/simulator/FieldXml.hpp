// The static world as MJCF: lights, floor, the green carpet with its white lines, both goals
// and the ball, from the field geometry in SimConfig (seed digest §3.2).
#pragma once

#include <string>

#include "SimConfig.hpp"

namespace sim {

// <asset> entries: one specular-free material per colour of the world and the robots.
std::string materialsXml(const Colours& colours);

// <worldbody> content: lights, the carpet and both goals (each a static body, "yellow_goal" and
// "blue_goal"): what collides (not the ball).
std::string fieldXml(const SimConfig& config);

// <worldbody> content: the floor and the painted lines, visual only, in a static body named
// MARKINGS_BODY (FieldXml.cpp says why they are not in the world body).
inline constexpr const char* MARKINGS_BODY = "markings";
std::string fieldMarkingsXml(const SimConfig& config);

// The ball's <body> with its free joint, named "ball".
std::string ballXml(const SimConfig& config);

// Where the field's features are, in metres in the world frame (the field frame of the
// report's Appendix A with +x towards the yellow goal when yellowGoalAtPositiveX). Tests use
// these to know where things should appear.
struct GoalPost {
  double x, y;    // m, axis of the post
  double radius;  // m
  double height;  // m
  bool yellow;
};
GoalPost goalPost(const FieldGeometry& f, bool positiveX, bool leftPost);

}  // namespace sim
