// Helpers for writing MJCF (MuJoCo's XML) text: numbers with enough digits to round-trip and
// attribute lists, so the model generators read like the XML they produce.
#pragma once

#include <cstdio>
#include <initializer_list>
#include <string>

#include "Pose.hpp"
#include "SimConfig.hpp"

namespace sim::mjcf {

inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

inline std::string nums(std::initializer_list<double> vs) {
  std::string s;
  for (double v : vs) s += (s.empty() ? "" : " ") + num(v);
  return s;
}

inline std::string vec(const Vec3& v) { return nums({v[0], v[1], v[2]}); }
inline std::string quat(const Mat3& R) {
  const Quat q = toQuat(R);
  return nums({q[0], q[1], q[2], q[3]});
}
inline std::string rgba(const Rgba& c) { return nums({c[0], c[1], c[2], c[3]}); }

// Collision filtering (MuJoCo: two geoms touch if contype(a) & conaffinity(b) or the
// reverse). Bit 0 is the world (carpet, goals, ball); robot i owns bit i+1 and accepts every
// bit but its own, so robots hit the world and each other but not themselves.
inline constexpr int WORLD_BIT = 1;
inline constexpr int MAX_ROBOTS = 6;
inline int robotBit(int robot) { return 1 << (robot + 1); }
inline int allRobotBits() { return ((1 << MAX_ROBOTS) - 1) << 1; }
inline int robotAffinity(int robot) { return WORLD_BIT | (allRobotBits() & ~robotBit(robot)); }

// Geom groups, so ray casts (sonar) and the renderer can choose what they see.
inline constexpr int GROUP_STATIC = 0;  // goals
inline constexpr int GROUP_FLOOR = 1;   // carpet and floor
inline constexpr int GROUP_ROBOT = 2;   // robot shells and bands
inline constexpr int GROUP_BALL = 3;
inline constexpr int GROUP_MARKINGS = 4;  // painted lines: seen by cameras only
inline constexpr int GROUP_VENUE = 5;     // the hall around the field (VenueXml): cameras only

}  // namespace sim::mjcf
