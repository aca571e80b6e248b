// The hall around the field and the rolling shutter (issue 16): what the cameras see beyond the
// carpet, laid out from a seed, touching nothing; rows read one after another while the head turns.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "CameraRenderer.hpp"
#include "MjcfText.hpp"
#include "SimTestWorld.hpp"
#include "VenueXml.hpp"

namespace {

int venueGeoms(const mjModel* m, bool& allVisualOnly) {
  int n = 0;
  allVisualOnly = true;
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (!name || std::string(name).rfind("venue_", 0) != 0) continue;
    ++n;
    if (m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0 || m->geom_group[g] != sim::mjcf::GROUP_VENUE)
      allVisualOnly = false;
  }
  return n;
}

// The share of the top camera's pixels above the field that are not the void's black.
double litAboveTheField(const sim::YuvFrame& f) {
  int lit = 0, n = 0;
  for (int y = 0; y < f.height / 4; ++y)
    for (int x = 0; x < f.width; ++x) {
      std::uint8_t Y, U, V;
      f.pixel(x, y, Y, U, V);
      lit += Y > 40 ? 1 : 0;
      ++n;
    }
  return static_cast<double>(lit) / n;
}

}  // namespace

TEST(Venue, OffByDefaultTheWorldHasNoHall) {
  sim::SimConfig c = simtest::config();
  ASSERT_FALSE(c.venue.enabled);
  EXPECT_EQ(sim::venueXml(c), "");
  sim::SimWorld w(c, {simtest::standingAt(0, 0, 0)});
  bool visualOnly = true;
  EXPECT_EQ(venueGeoms(w.model(), visualOnly), 0);
  simtest::hold(w, 0, sim::standPose(1.0f), 0.2);
  EXPECT_LT(litAboveTheField(w.render(0, sim::Camera::Top)), 0.05) << "a black void beyond the goal";
}

TEST(Venue, TheHallIsSeenBeyondTheFieldAndTouchesNothing) {
  sim::SimConfig c = simtest::config();
  c.venue.enabled = true;
  sim::SimWorld w(c, {simtest::standingAt(0, 0, 0)});
  bool visualOnly = false;
  const int n = venueGeoms(w.model(), visualOnly);
  // 4 walls, 4 per person (two legs, body, head), 3 per table, and boards.
  EXPECT_GT(n, 4 + 4 * c.venue.people + 3 * c.venue.tables) << n;
  EXPECT_TRUE(visualOnly);
  int lamps = 0;
  for (int l = 0; l < w.model()->nlight; ++l)
    if (std::string(mj_id2name(w.model(), mjOBJ_LIGHT, l)).rfind("venue_lamp", 0) == 0) ++lamps;
  EXPECT_EQ(lamps, c.venue.lamps);
  EXPECT_LE(w.model()->nlight + 1, 8) << "the lamps, the field's lights and the headlight: GL lights 8";
  simtest::hold(w, 0, sim::standPose(1.0f), 0.2);
  EXPECT_GT(litAboveTheField(w.render(0, sim::Camera::Top)), 0.8) << "walls, boards and people beyond the goal";
  // The robot stands as it does without the hall: nothing of it is in the physics.
  EXPECT_EQ(simtest::hold(w, 0, sim::standPose(1.0f), 1.0), 0);
}

TEST(Venue, OneSeedOneHall) {
  sim::SimConfig a = simtest::config();
  a.venue.enabled = true;
  sim::SimConfig b = a;
  const std::string first = sim::venueXml(a);
  EXPECT_EQ(first, sim::venueXml(b));
  b.venue.seed = 2;
  EXPECT_NE(first, sim::venueXml(b));
  b = a;
  b.venue.people = 0;
  EXPECT_EQ(sim::venueXml(b).find("person"), std::string::npos);
}

TEST(Venue, BadSettingsAreRefusedByName) {
  for (const auto& [key, value] : {std::pair{"venue.lamps", "7"}, {"venue.wall_distance", "0.1"},
                                   {"venue.lamp_spread", "1.5"}, {"camera.rolling_shutter", "-0.01"}}) {
    const std::string path = ::testing::TempDir() + "/venue-bad-" + std::to_string(::getpid()) + ".cfg";
    {
      FILE* f = std::fopen(path.c_str(), "w");
      ASSERT_NE(f, nullptr);
      std::fprintf(f, "%s = %s\n", key, value);
      std::fclose(f);
    }
    try {
      (void)sim::loadSimulatorConfig(path);
      ADD_FAILURE() << key << " = " << value << " was taken";
    } catch (const sim::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
    std::remove(path.c_str());
  }
}

// A vertical line, the camera turning left at 2 rad/s with a 30 ms readout: the bottom row is
// read 30 ms after the top, when the scene stood f * 2 * 0.03 pixels further right.
TEST(RollingShutter, AVerticalEdgeLeansByTheTurnDuringTheReadout) {
  const int w = 160, h = 121;
  const double f = 200;
  std::vector<std::uint8_t> img(static_cast<std::size_t>(w) * h * 3, 0), tmp;
  for (int y = 0; y < h; ++y)
    for (int c = 0; c < 3; ++c) img[(static_cast<std::size_t>(y) * w + 80) * 3 + c] = 255;
  const auto column = [&](int y) {
    for (int x = 0; x < w; ++x)
      if (img[(static_cast<std::size_t>(y) * w + x) * 3] == 255) return x;
    return -1;
  };
  std::vector<std::uint8_t> still = img;
  sim::rollingShutter(still, tmp, w, h, f, 0, 0, 0.03);
  EXPECT_EQ(still, img) << "no turn, no skew";
  sim::rollingShutter(img, tmp, w, h, f, 0, 2.0, 0.03);
  EXPECT_EQ(column(h / 2), 80) << "the middle row is the rendered instant";
  EXPECT_EQ(column(h - 1) - column(0), 12) << "f * rate * readout = 200 * 2 * 0.03";
  EXPECT_GT(column(h - 1), 80);

  // Looking up at 2 rad/s: a horizontal line's rows move down the later they are read, so the
  // line, at the middle row, is seen where rows above the middle take their pixels from below.
  std::vector<std::uint8_t> rows(static_cast<std::size_t>(w) * h * 3, 0);
  for (int x = 0; x < w; ++x) rows[(static_cast<std::size_t>(h / 2 - 30) * w + x) * 3] = 255;
  sim::rollingShutter(rows, tmp, w, h, f, 2.0, 0, 0.03);
  int lineRow = -1;
  for (int y = 0; y < h; ++y)
    if (rows[(static_cast<std::size_t>(y) * w + 5) * 3] == 255) lineRow = y;
  // Row y shows source row y - k (y - mid), k = f * rate * readout / (h - 1) = 0.1: the line at
  // source row mid - 30 is seen at y with y - 0.1 (y - mid) = mid - 30, y = mid - 33.
  EXPECT_EQ(lineRow, h / 2 - 33);
}

TEST(RollingShutter, OnlyWhileTheHeadTurns) {
  sim::SimConfig plain = simtest::config();
  sim::SimConfig rolling = plain;
  rolling.camera.rollingShutter = 0.03f;
  sim::SimWorld a(plain, {simtest::standingAt(0, 0, 0)});
  sim::SimWorld b(rolling, {simtest::standingAt(0, 0, 0)});
  JointValues pose = sim::standPose(1.0f);
  simtest::hold(a, 0, pose, 0.5);
  simtest::hold(b, 0, pose, 0.5);
  EXPECT_EQ(a.render(0, sim::Camera::Top).yuyv, b.render(0, sim::Camera::Top).yuyv);
  pose.angles[body::Joints::HeadYaw] = 1.0f;
  simtest::hold(a, 0, pose, 0.05);
  simtest::hold(b, 0, pose, 0.05);
  EXPECT_NE(a.render(0, sim::Camera::Top).yuyv, b.render(0, sim::Camera::Top).yuyv);
}
