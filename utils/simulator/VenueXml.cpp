#include "VenueXml.hpp"

#include <array>
#include <cmath>
#include <random>
#include <sstream>

#include "MjcfText.hpp"

namespace sim {

using namespace mjcf;

namespace {

constexpr double MM = 0.001;

// Colours a hall holds. Walls and floors are mostly neutral; boards, clothes and the things on
// tables are anything, including the field's own colours (orange shirts, yellow and sky-blue
// boards, pink bags), which is what makes a real venue hard for a colour table (§4.8).
const std::array<Rgba, 6> kWalls = {{{0.78f, 0.76f, 0.70f, 1}, {0.85f, 0.85f, 0.83f, 1}, {0.62f, 0.62f, 0.64f, 1},
                                     {0.70f, 0.66f, 0.58f, 1}, {0.35f, 0.35f, 0.38f, 1}, {0.90f, 0.88f, 0.82f, 1}}};
const std::array<Rgba, 12> kColoured = {{{0.92f, 0.92f, 0.92f, 1}, {0.10f, 0.10f, 0.12f, 1}, {0.15f, 0.25f, 0.55f, 1},
                                         {0.75f, 0.12f, 0.12f, 1}, {0.95f, 0.50f, 0.10f, 1}, {0.95f, 0.85f, 0.20f, 1},
                                         {0.35f, 0.70f, 0.90f, 1}, {0.20f, 0.50f, 0.25f, 1}, {0.55f, 0.40f, 0.25f, 1},
                                         {0.90f, 0.45f, 0.60f, 1}, {0.45f, 0.45f, 0.47f, 1}, {0.30f, 0.20f, 0.40f, 1}}};
const std::array<Rgba, 4> kSkin = {{{0.92f, 0.76f, 0.62f, 1}, {0.80f, 0.62f, 0.48f, 1}, {0.55f, 0.38f, 0.26f, 1},
                                    {0.36f, 0.24f, 0.16f, 1}}};
const std::array<Rgba, 4> kTrousers = {{{0.12f, 0.12f, 0.16f, 1}, {0.18f, 0.24f, 0.40f, 1}, {0.30f, 0.28f, 0.25f, 1},
                                        {0.55f, 0.52f, 0.45f, 1}}};

class Hall {
 public:
  explicit Hall(const SimConfig& c)
      : v_(c.venue),
        rng_(c.venue.seed),
        cx_((c.field.length / 2 + c.field.borderLength) * MM),
        cy_((c.field.width / 2 + c.field.borderWidth) * MM) {}

  std::string xml() {
    walls();
    boards();
    for (int i = 0; i < v_.tables; ++i) table(i);
    for (int i = 0; i < v_.people; ++i) person(i);
    lamps();
    return o_.str();
  }

 private:
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  template <std::size_t N>
  const Rgba& pick(const std::array<Rgba, N>& colours) {
    return colours[std::uniform_int_distribution<std::size_t>(0, N - 1)(rng_)];
  }

  void box(const std::string& name, const std::string& material, const Rgba& colour, const Vec3& centre,
           const Vec3& half, double yaw = 0) {
    o_ << "    <geom name=\"venue_" << name << "\" type=\"box\" material=\"" << material << "\" rgba=\""
       << rgba(colour) << "\" contype=\"0\" conaffinity=\"0\" group=\"" << GROUP_VENUE << "\" pos=\"" << vec(centre)
       << "\" size=\"" << vec(half) << "\"";
    if (yaw != 0) o_ << " quat=\"" << quat(rotZ(yaw)) << "\"";
    o_ << "/>\n";
  }
  void capsule(const std::string& name, const Rgba& colour, double radius, const Vec3& from, const Vec3& to) {
    o_ << "    <geom name=\"venue_" << name << "\" type=\"capsule\" material=\"venue_matte\" rgba=\"" << rgba(colour)
       << "\" contype=\"0\" conaffinity=\"0\" group=\"" << GROUP_VENUE << "\" size=\"" << num(radius)
       << "\" fromto=\"" << vec(from) << ' ' << vec(to) << "\"/>\n";
  }

  // A point on the ring between the carpet's edge plus `inner` and plus `outer`, with the
  // direction facing the field.
  void ringPoint(double inner, double outer, double& x, double& y, double& yawToField) {
    const double depth = uniform(inner, outer);
    const double ex = cx_ + depth, ey = cy_ + depth;
    const double perimeter = 4 * (ex + ey);
    double s = uniform(0, perimeter);
    if (s < 2 * ex) {
      x = s - ex, y = ey, yawToField = -M_PI / 2;
    } else if ((s -= 2 * ex) < 2 * ey) {
      x = ex, y = s - ey, yawToField = M_PI;
    } else if ((s -= 2 * ey) < 2 * ex) {
      x = ex - s, y = -ey, yawToField = M_PI / 2;
    } else {
      s -= 2 * ex;
      x = -ex, y = ey - s, yawToField = 0;
    }
  }

  void walls() {
    const double d = v_.wallDistance, h = v_.wallHeight, t = 0.05;
    const double ex = cx_ + d, ey = cy_ + d;
    struct Wall {
      const char* name;
      Vec3 centre, half;
      bool alongX;
      double inward;  // the sign of the wall's inward normal along its axis
    };
    const Wall ws[] = {{"wall_north", {0, ey + t, h / 2}, {ex + 2 * t, t, h / 2}, true, -1},
                       {"wall_south", {0, -ey - t, h / 2}, {ex + 2 * t, t, h / 2}, true, 1},
                       {"wall_east", {ex + t, 0, h / 2}, {t, ey, h / 2}, false, -1},
                       {"wall_west", {-ex - t, 0, h / 2}, {t, ey, h / 2}, false, 1}};
    for (const Wall& w : ws) {
      box(w.name, "venue_matte", pick(kWalls), w.centre, w.half);
      // Windows: bright panes with dark frames' worth of wall between them, 0-3 a wall.
      const int windows = std::uniform_int_distribution<int>(0, 3)(rng_);
      const double length = w.alongX ? ex : ey;
      for (int i = 0; i < windows; ++i) {
        const double along = uniform(-length + 1, length - 1), hw = uniform(0.5, 1.2), hh = uniform(0.4, 0.8);
        const double z = std::min(h - hh - 0.1, uniform(1.3, 2.6));
        const Vec3 at = w.alongX ? Vec3{along, w.centre[1] + w.inward * (t + 0.005), z}
                                 : Vec3{w.centre[0] + w.inward * (t + 0.005), along, z};
        const Vec3 half = w.alongX ? Vec3{hw, 0.004, hh} : Vec3{0.004, hw, hh};
        const float sky = static_cast<float>(uniform(0.8, 1.0));
        box(std::string(w.name) + "_window" + std::to_string(i), "venue_window", {sky * 0.85f, sky * 0.92f, sky, 1}, at,
            half);
      }
    }
  }

  // Advertising boards just beyond the carpet, in runs of 1-3 m with gaps.
  void boards() {
    const double gap = 0.35;
    int n = 0;
    for (int side = 0; side < 4; ++side) {
      const bool alongX = side < 2;
      const double length = alongX ? cx_ : cy_;
      const double across = (alongX ? cy_ : cx_) + gap;
      double s = -length;
      while (s < length) {
        const double run = std::min(uniform(1.0, 3.0), length - s);
        if (uniform(0, 1) < 0.75) {
          const double hh = uniform(0.25, 0.45), mid = s + run / 2;
          const double sign = side % 2 ? -1 : 1;
          const Vec3 centre = alongX ? Vec3{mid, sign * across, hh} : Vec3{sign * across, mid, hh};
          const Vec3 half = alongX ? Vec3{run / 2, 0.02, hh} : Vec3{0.02, run / 2, hh};
          box("board" + std::to_string(n++), "venue_matte", pick(kColoured), centre, half);
        }
        s += run + uniform(0.2, 1.5);
      }
    }
  }

  void table(int i) {
    double x, y, yaw;
    ringPoint(0.9, v_.wallDistance - 0.6, x, y, yaw);  // wall_distance >= 1.5 (SimConfig)
    const std::string name = "table" + std::to_string(i);
    const Rgba top = uniform(0, 1) < 0.5 ? Rgba{0.85f, 0.85f, 0.85f, 1} : Rgba{0.45f, 0.32f, 0.22f, 1};
    box(name, "venue_matte", top, {x, y, 0.73}, {0.4, 0.8, 0.02}, yaw);
    box(name + "_skirt", "venue_matte", {0.20f, 0.20f, 0.22f, 1}, {x, y, 0.36}, {0.36, 0.76, 0.35}, yaw);
    // Something on it (a laptop, a box, a bag), on the top in the table's own frame. One draw a
    // statement: the order of a call's arguments is the compiler's, and one seed must be one hall.
    // (This order is the one GCC gave the first version's single call, so the halls measured in
    // utils/simulator/README.md stay the same.)
    const double turn = uniform(-M_PI, M_PI);
    const double hx = uniform(0.1, 0.2), hy = uniform(0.12, 0.25), hz = uniform(0.03, 0.1);
    const double along = uniform(-0.2, 0.2), across = uniform(-0.5, 0.5);
    const Rgba& colour = pick(kColoured);
    const double c = std::cos(yaw), s = std::sin(yaw);
    box(name + "_thing", "venue_matte", colour, {x + c * along - s * across, y + s * along + c * across, 0.75 + hz},
        {hx, hy, hz}, turn);
  }

  void person(int i) {
    double x, y, yaw;
    ringPoint(0.7, v_.wallDistance - 0.3, x, y, yaw);
    const double s = uniform(0.88, 1.08);  // height: about 1.55-1.90 m
    const std::string name = "person" + std::to_string(i);
    const Rgba& legs = pick(kTrousers);
    for (int side : {-1, 1}) {
      const double ox = -std::sin(yaw) * 0.09 * side, oy = std::cos(yaw) * 0.09 * side;
      capsule(name + (side < 0 ? "_leg_r" : "_leg_l"), legs, 0.075 * s, {x + ox, y + oy, 0.08 * s},
              {x + ox, y + oy, 0.82 * s});
    }
    capsule(name + "_body", pick(kColoured), 0.17 * s, {x, y, 1.0 * s}, {x, y, 1.38 * s});
    o_ << "    <geom name=\"venue_" << name << "_head\" type=\"sphere\" material=\"venue_matte\" rgba=\""
       << rgba(pick(kSkin)) << "\" contype=\"0\" conaffinity=\"0\" group=\"" << GROUP_VENUE << "\" size=\""
       << num(0.11 * s) << "\" pos=\"" << nums({x, y, 1.68 * s}) << "\"/>\n";
  }

  // Spot lights under the ceiling in a row along the field, each of its own strength.
  void lamps() {
    const double z = v_.wallHeight - 0.2;
    for (int i = 0; i < v_.lamps; ++i) {
      const double x = v_.lamps == 1 ? 0 : -cx_ * 0.8 + 1.6 * cx_ * i / (v_.lamps - 1);
      const double y = uniform(-cy_ * 0.5, cy_ * 0.5);
      // Together about as bright on the field as the even side light they replace (the colour
      // tables were calibrated under that light, as a team calibrates at each venue, §4.8);
      // where they overlap, and with their own strengths, the field is lit unevenly.
      const double b = 0.35 / v_.lamps * (1 + v_.lampSpread * uniform(-1, 1));  // 0.07 each for 5
      o_ << "    <light name=\"venue_lamp" << i << "\" directional=\"false\" castshadow=\""
         << (i < v_.shadows ? "true" : "false") << "\" pos=\"" << nums({x, y, z}) << "\" dir=\""
         << nums({uniform(-0.2, 0.2), uniform(-0.2, 0.2), -1}) << "\" cutoff=\"60\" exponent=\"2\" diffuse=\""
         << nums({b, b, b * 0.95}) << "\" specular=\"0 0 0\"/>\n";
    }
  }

  const VenueConfig& v_;
  std::mt19937 rng_;
  const double cx_, cy_;  // m, the carpet's half extents
  std::ostringstream o_;
};

}  // namespace

std::string venueMaterialsXml(const SimConfig& config) {
  if (!config.venue.enabled) return "";
  // Matte like the field's materials; windows glow (daylight, not lit by the hall's lamps).
  return "    <material name=\"venue_matte\" specular=\"0\" shininess=\"0\" reflectance=\"0\"/>\n"
         "    <material name=\"venue_window\" emission=\"0.9\" specular=\"0\" shininess=\"0\" reflectance=\"0\"/>\n";
}

std::string venueXml(const SimConfig& config) {
  if (!config.venue.enabled) return "";
  // In a static body of its own, not the world body: MuJoCo 2.2 tries every world-body geom
  // against every body's geoms each collision pass, contype or not (fieldMarkingsXml, FieldXml.cpp).
  return "    <body name=\"venue\">\n" + Hall(config).xml() + "    </body>\n";
}

}  // namespace sim
