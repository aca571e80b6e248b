#include "FieldXml.hpp"

#include <cmath>
#include <sstream>

#include "MjcfText.hpp"

namespace sim {

using namespace mjcf;

namespace {

constexpr double MM = 0.001;
constexpr double LINE_THICKNESS = 0.002;  // m: painted lines stand 2 mm proud of the carpet plane

std::string staticCollision() {
  return " contype=\"" + std::to_string(WORLD_BIT) + "\" conaffinity=\"" +
         std::to_string(WORLD_BIT | allRobotBits()) + "\" group=\"" + std::to_string(GROUP_STATIC) + "\"";
}

// A painted line segment: a flat box, visual only (robots and the ball roll over paint).
void line(std::ostream& o, const std::string& name, double cx, double cy, double hx, double hy,
          double yaw = 0) {
  o << "    <geom name=\"" << name << "\" type=\"box\" material=\"line\" contype=\"0\" conaffinity=\"0\""
    << " group=\"" << GROUP_MARKINGS << "\" pos=\"" << nums({cx, cy, LINE_THICKNESS / 2}) << "\" size=\""
    << nums({hx, hy, LINE_THICKNESS / 2}) << "\"";
  if (yaw != 0) o << " quat=\"" << quat(rotZ(yaw)) << "\"";
  o << "/>\n";
}

void bar(std::ostream& o, const std::string& name, const std::string& material, double radius,
         const Vec3& from, const Vec3& to) {
  o << "    <geom name=\"" << name << "\" type=\"cylinder\" material=\"" << material << "\"" << staticCollision()
    << " size=\"" << num(radius) << "\" fromto=\"" << vec(from) << ' ' << vec(to) << "\"/>\n";
}

void goal(std::ostream& o, const FieldGeometry& f, bool positiveX) {
  const bool yellow = positiveX == f.yellowGoalAtPositiveX;
  const std::string colour = yellow ? "yellow" : "blue";
  const std::string material = yellow ? "yellow_goal" : "blue_goal";
  const double s = positiveX ? 1 : -1;
  const double x = s * f.goalPostX() * MM;
  const double halfWidth = f.goalWidth / 2 * MM;
  const double postR = f.goalPostDiameter / 2 * MM;
  const double barR = f.goalBarDiameter / 2 * MM;
  const double height = f.goalPostHeight * MM;
  const double support = f.goalSupport * MM;
  const double supportR = 0.015;  // m: thin tubes, so they read as frame rather than goal
  const double back = x + s * support;
  for (int side : {-1, 1}) {
    const double y = side * halfWidth;
    const std::string post = "goal_" + colour + (side > 0 ? "_left" : "_right");
    bar(o, post, material, postR, {x, y, 0}, {x, y, height});
    // The support triangle: a ground tube backwards and a strut from the post to its end.
    bar(o, post + "_ground", "goal_support", supportR, {x, y, supportR}, {back, y, supportR});
    bar(o, post + "_strut", "goal_support", supportR, {x, y, support}, {back, y, supportR});
  }
  bar(o, "goal_" + colour + "_crossbar", material, barR, {x, -halfWidth, height - barR},
      {x, halfWidth, height - barR});
  bar(o, "goal_" + colour + "_back", "goal_support", supportR, {back, -halfWidth, supportR},
      {back, halfWidth, supportR});
}

}  // namespace

GoalPost goalPost(const FieldGeometry& f, bool positiveX, bool leftPost) {
  return {(positiveX ? 1 : -1) * f.goalPostX() * MM, (leftPost ? 1 : -1) * f.goalWidth / 2 * MM,
          f.goalPostDiameter / 2 * MM, f.goalPostHeight * MM, positiveX == f.yellowGoalAtPositiveX};
}

std::string materialsXml(const Colours& c) {
  std::ostringstream o;
  auto mat = [&](const char* name, const Rgba& colour, double emission = 0) {
    // No specular highlight: a camera's colour classes should not depend on the view angle.
    o << "    <material name=\"" << name << "\" rgba=\"" << rgba(colour) << "\" emission=\"" << num(emission)
      << "\" specular=\"0\" shininess=\"0\" reflectance=\"0\"/>\n";
  };
  mat("carpet", c.carpet);
  mat("floor", c.floor);
  // Paint glows a little so the 2 mm edges of the line segments read as line, not as seams.
  mat("line", c.line, 0.6);
  mat("yellow_goal", c.yellowGoal);
  mat("blue_goal", c.blueGoal);
  mat("goal_support", c.goalSupport);
  mat("ball", c.ball);
  mat("robot_body", c.robotBody);
  mat("robot_joint", c.robotJoint);
  mat("red_band", c.redBand);
  mat("blue_band", c.blueBand);
  return o.str();
}

std::string fieldXml(const SimConfig& config) {
  const FieldGeometry& f = config.field;
  std::ostringstream o;
  o << "    <light name=\"sun\" directional=\"true\" castshadow=\"false\" pos=\"0 0 6\" dir=\"0 0 -1\""
       " diffuse=\"0.45 0.45 0.45\" specular=\"0 0 0\"/>\n";
  // In a hall with lamps (venue.enabled) they light the field instead of this even side light.
  if (!config.venue.enabled || config.venue.lamps == 0)
    o << "    <light name=\"side\" directional=\"true\" castshadow=\"false\" pos=\"0 0 6\" dir=\"0.3 0.2 -1\""
         " diffuse=\"0.25 0.25 0.25\" specular=\"0 0 0\"/>\n";
  // The carpet: the one collision plane (infinite for contacts; drawn at its real size).
  const double carpetX = (f.length / 2 + f.borderLength) * MM;
  const double carpetY = (f.width / 2 + f.borderWidth) * MM;
  o << "    <geom name=\"carpet\" type=\"plane\" material=\"carpet\" size=\"" << nums({carpetX, carpetY, 0.1})
    << "\" contype=\"" << WORLD_BIT << "\" conaffinity=\"" << (WORLD_BIT | allRobotBits()) << "\" group=\""
    << GROUP_FLOOR << "\" friction=\"0.5 0.005 0.0001\" condim=\"3\"/>\n";
  // Each goal in a static body of its own (no joint: welded to the world) rather than in the world
  // body, for the match speed (issue 15): MuJoCo 2.2 tries every geom of the world body against
  // every geom of every body in each of a cycle's five collision passes, while a body's geoms go
  // through its sort-and-sweep broadphase and meet only what is near them. The contacts are the
  // same; only their order in the solver differs when a goal is touched (the contacts of a goal now
  // follow those of the world body), so such a run rounds differently from before.
  for (const bool positiveX : {true, false}) {
    o << "    <body name=\"" << (positiveX == f.yellowGoalAtPositiveX ? "yellow" : "blue") << "_goal\">\n";
    goal(o, f, positiveX);
    o << "    </body>\n";
  }
  return o.str();
}

std::string fieldMarkingsXml(const SimConfig& config) {
  const FieldGeometry& f = config.field;
  const double carpetX = (f.length / 2 + f.borderLength) * MM;
  const double carpetY = (f.width / 2 + f.borderWidth) * MM;
  std::ostringstream o;
  // Issue 15's match speed: everything here is visual only (contype 0), and in a body of its own
  // (no joint: welded to the world, static for the renderer and the rays as before). MuJoCo 2.2's
  // broadphase pairs the world body with every body and tries each of its geoms against each geom
  // of that body, whatever their contype, five times a DCM cycle: the 87 painted line segments in
  // the world body were 87 of its 105 geoms, and a 6-robot cycle's collision detection spent most
  // of its time rejecting them. A body whose geoms cannot collide is left out of the broadphase.
  o << "    <body name=\"" << MARKINGS_BODY << "\">\n";
  o << "    <geom name=\"floor\" type=\"plane\" material=\"floor\" size=\"" << nums({carpetX + 8, carpetY + 8, 0.1})
    << "\" pos=\"0 0 -0.005\" contype=\"0\" conaffinity=\"0\" group=\"" << GROUP_FLOOR << "\"/>\n";

  // Lines: every dimension is outer edge to outer edge (§3.2), so centres sit lw/2 inside.
  const double lw = f.lineWidth * MM, h = lw / 2;
  const double L = f.length * MM, W = f.width * MM;
  const double goalLineX = L / 2 - h, sideLineY = W / 2 - h;
  line(o, "line_goal_pos", goalLineX, 0, h, W / 2);
  line(o, "line_goal_neg", -goalLineX, 0, h, W / 2);
  line(o, "line_side_left", 0, sideLineY, L / 2, h);
  line(o, "line_side_right", 0, -sideLineY, L / 2, h);
  line(o, "line_halfway", 0, 0, h, sideLineY);
  const double boxFrontX = L / 2 - f.goalBoxLength * MM + h;  // centre of the box's front line
  const double boxSideY = f.goalBoxWidth * MM / 2 - h;
  for (int s : {1, -1}) {
    const std::string tag = s > 0 ? "pos" : "neg";
    line(o, "line_box_front_" + tag, s * boxFrontX, 0, h, boxSideY + h);
    const double sideCx = s * (boxFrontX + goalLineX) / 2, sideHx = (goalLineX - boxFrontX) / 2;
    line(o, "line_box_left_" + tag, sideCx, boxSideY, sideHx, h);
    line(o, "line_box_right_" + tag, sideCx, -boxSideY, sideHx, h);
    const double cross = f.penaltyCrossSize * MM / 2;
    line(o, "cross_x_" + tag, s * f.penaltyCrossX * MM, 0, cross, h);
    line(o, "cross_y_" + tag, s * f.penaltyCrossX * MM, 0, h, cross);
  }
  // The centre circle as tangent segments; 72 keeps the polygon within 0.6 mm of the circle.
  const double r = f.centreCircleDiameter * MM / 2 - h;
  const int segments = 72;
  // Long enough to meet at the line's outer edge: no notches there, overlap on the inside.
  const double halfChord = (r + h) * std::tan(M_PI / segments) * 1.01;
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * M_PI * i / segments;
    line(o, "circle_" + std::to_string(i), r * std::cos(a), r * std::sin(a), halfChord, h, a + M_PI / 2);
  }
  o << "    </body>\n";
  return o.str();
}

std::string ballXml(const SimConfig& config) {
  const BallConfig& b = config.ball;
  const double r = b.radius * MM;
  std::ostringstream o;
  // condim 6: sliding, torsional and rolling friction, so a kicked ball slows and stops.
  o << "    <body name=\"ball\" pos=\"" << nums({0, 0, r}) << "\">\n"
    << "      <freejoint name=\"ball\"/>\n"
    << "      <geom name=\"ball\" type=\"sphere\" material=\"ball\" size=\"" << num(r) << "\" mass=\""
    << num(b.mass * 0.001) << "\" condim=\"6\" friction=\""
    << nums({b.slidingFriction, 0.005, b.rollingFriction}) << "\" contype=\"" << WORLD_BIT
    << "\" conaffinity=\"" << (WORLD_BIT | allRobotBits()) << "\" group=\"" << GROUP_BALL << "\"/>\n"
    << "    </body>\n";
  return o.str();
}

}  // namespace sim
