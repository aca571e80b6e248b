// The sonar's own ray casts (SonarRays.hpp, issue 15's match speed) must be mj_ray's: the same
// nearest geom at the same distance, bit for bit, and the sonar must read what the mj_ray
// version of SimWorld::sampleSonar read, in a crowd of robots by a goal with the ball among them.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "FootSensors.hpp"
#include "RobotXml.hpp"
#include "SimTestWorld.hpp"
#include "SonarRays.hpp"
#include "types/body.hpp"

namespace {

constexpr std::array<mjtByte, mjNGROUP> kGroups = {1, 0, 1, 1, 0, 0};  // SimWorld.cpp's SONAR_GROUPS

// Six robots close together in front of the yellow goal (x = 2975 mm), facing all ways, the
// ball among them, after half a second holding STAND (two of them limp, falling).
std::vector<sim::RobotSetup> crowd() {
  return {simtest::standingAt(2600, 500, 0.3), simtest::standingAt(2850, 200, 3.0),
          simtest::standingAt(2400, -100, -1.2), simtest::standingAt(2700, -500, 1.6, sim::Team::Blue),
          simtest::standingAt(2200, 300, 0.0, sim::Team::Blue), simtest::standingAt(1900, -400, 2.4, sim::Team::Blue)};
}

void settle(sim::SimWorld& w, int cycles) {
  for (int c = 0; c < cycles; ++c) {
    for (int i = 0; i < w.robotCount(); ++i) w.command(i, sim::standPose(i == 1 || i == 4 ? 0.0f : 1.0f));
    w.step10ms();
  }
}

// SimWorld::sampleSonar as it was with mj_ray: one side's echoes.
std::vector<float> sonarWithMjRay(const sim::SimWorld& w, int robot, int side) {
  const mjModel* m = w.model();
  const mjData* d = const_cast<sim::SimWorld&>(w).data();
  const std::string name = sim::robotPrefix(robot) + (side == 0 ? sim::robotnames::LEFT_SONAR_SITE
                                                                   : sim::robotnames::RIGHT_SONAR_SITE);
  const int site = mj_name2id(m, mjOBJ_SITE, name.c_str());
  const int torso = mj_name2id(m, mjOBJ_BODY, (sim::robotPrefix(robot) + sim::robotnames::TORSO).c_str());
  const mjtNum* p = d->site_xpos + 3 * site;
  const mjtNum* R = d->site_xmat + 9 * site;
  const double half = w.config().sensors.sonarHalfAngle * M_PI / 180;
  std::vector<double> hits;
  for (int ia = -2; ia <= 2; ++ia)
    for (int ib = -1; ib <= 1; ++ib) {
      const double a = half * ia / 2, b = half * ib / 2;
      const double local[3] = {std::cos(b) * std::cos(a), std::cos(b) * std::sin(a), std::sin(b)};
      const mjtNum dir[3] = {R[0] * local[0] + R[1] * local[1] + R[2] * local[2],
                             R[3] * local[0] + R[4] * local[1] + R[5] * local[2],
                             R[6] * local[0] + R[7] * local[1] + R[8] * local[2]};
      mjtNum start[3] = {p[0], p[1], p[2]};
      double travelled = 0;
      for (int tries = 0; tries < 8; ++tries) {
        int geom = -1;
        const mjtNum dist = mj_ray(m, d, start, dir, kGroups.data(), 1, -1, &geom);
        if (dist < 0) break;
        const int group = m->geom_group[geom];
        const bool own = m->body_rootid[m->geom_bodyid[geom]] == torso;
        if (!own && group >= 0 && group < mjNGROUP && kGroups[group]) {
          hits.push_back(travelled + dist);
          break;
        }
        travelled += dist + 1e-4;
        for (int i = 0; i < 3; ++i) start[i] += dir[i] * (dist + 1e-4);
      }
    }
  namespace Sn = body::Sonar;
  return sim::sonarEchoes(hits, Sn::ECHOES, Sn::MIN_RANGE, Sn::MAX_RANGE);
}

}  // namespace

TEST(SonarRays, CastIsMjRay) {
  sim::SimWorld w(simtest::config(), crowd());
  w.placeBall(2500, 100);
  settle(w, 50);
  const mjModel* m = w.model();
  const mjData* d = w.data();
  const sim::SonarRays rays(m, kGroups);
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> x(1500, 3400), y(-1000, 1000), z(0.02, 0.6), u(-1, 1);
  std::vector<int> nearby;
  std::set<int> hitTypes;
  int hits = 0;
  for (int k = 0; k < 20000; ++k) {
    const mjtNum from[3] = {x(rng) / 1000, y(rng) / 1000, z(rng)};
    mjtNum dir[3] = {u(rng), u(rng), u(rng)};
    const mjtNum n = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    if (n < 0.1) continue;
    for (mjtNum& c : dir) c /= n;
    int expectedGeom = -2, geom = -2;
    const mjtNum expected = mj_ray(m, d, from, dir, kGroups.data(), 1, -1, &expectedGeom);
    const mjtNum got = rays.cast(d, rays.all(), from, dir, &geom);
    ASSERT_EQ(geom, expectedGeom) << "ray " << k;
    ASSERT_EQ(got, expected) << "ray " << k;  // bit for bit
    // Narrowed to what lies within 1 m: the same answer whenever mj_ray's is that near.
    rays.near(d, from, 1.0, nearby);
    const mjtNum close = rays.cast(d, nearby, from, dir, &geom);
    if (expected >= 0 && expected <= 1.0) {
      ASSERT_EQ(geom, expectedGeom) << "ray " << k;
      ASSERT_EQ(close, expected) << "ray " << k;
    } else {
      ASSERT_TRUE(close < 0 || close > 1.0) << "ray " << k << ": " << close;
    }
    if (expected >= 0) {
      ++hits;
      hitTypes.insert(m->geom_type[expectedGeom]);
    }
  }
  EXPECT_GT(hits, 10000);
  // Planes (the carpet), spheres (heads, shoulders, the ball), capsules (limbs), boxes (chests,
  // feet) and cylinders (goals) were all hit.
  EXPECT_EQ(hitTypes.size(), 5u);
  EXPECT_LT(rays.all().size(), static_cast<std::size_t>(m->ngeom));  // the paint is not looked at
}

TEST(SonarRays, SonarReadsAsWithMjRay) {
  sim::SimWorld w(simtest::config(), crowd());
  w.placeBall(2500, 100, -300, 0);
  int echoes = 0;
  for (int c = 1; c <= 80; ++c) {
    settle(w, 1);
    if (w.cycle() % 10 != 0) continue;  // the sonar is sampled every 100 ms
    for (int i = 0; i < w.robotCount(); ++i)
      for (int side = 0; side < 2; ++side) {
        const std::vector<float> expected = sonarWithMjRay(w, i, side);
        for (std::size_t e = 0; e < body::Sonar::ECHOES; ++e) {
          const float got = w.sensorsNow(i).sonar[body::Sonar::index(side == 0 ? body::Sonar::Left : body::Sonar::Right, e)];
          ASSERT_EQ(got, expected[e]) << "robot " << i << " side " << side << " echo " << e << " cycle " << w.cycle();
          echoes += expected[e] < body::Sonar::MAX_RANGE;
        }
      }
  }
  EXPECT_GT(echoes, 20);  // the crowd is heard
}
