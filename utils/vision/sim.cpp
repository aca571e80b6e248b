// vision_sim: vision measured on simulated frames. Places robots and the ball in the
// simulator's world (SimWorld), renders the observer's two cameras for each placement, labels
// every frame from the ground truth projected through that camera's geometry (§4.3-4.6), and,
// given a colour table, runs the pipeline and prints precision, recall and error per object
// type (ball, posts, robots) and the ball's distance error by range.
//
//   vision_sim --out DIR [--placements N] [--seed S] [--config SIM.cfg] [--table T.ctable] [--overlays 1]
//              [--geometry truth|kinematics]
//
// DIR gets the layout of ../shared/data/bhuman2009 (frames/NNN.png holding the YUYV bytes,
// meta.json with each frame's camera pose, camera and joint angles), so `vision`,
// `vision_train` and `vision_eval` read it too, plus
//   sim.labels   the evaluator's labels (tests/vision/bhuman2009.labels format), from truth;
//   sim.samples  colour samples from truth for vision_train (§4.8): discs well inside the
//                ball, posts, team bands and chests, on carpet away from every line, on the
//                lines' centres, and on the dark floor beyond the carpet;
//   robots.txt   the other robots in each frame (team, feet and head pixels, distance);
//   truth/NNNN.png (--overlays 1) each frame with its labels and samples drawn, to check them.
// The labels always come from the true camera pose. The geometry given to vision is the true
// one too by default (the figures then measure vision alone); `--geometry kinematics` gives it
// runswift's own, from the joint angles through the kinematic chain (§4.3), as on the robot.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "Evaluation.hpp"
#include "FrameSet.hpp"
#include "Overlay.hpp"
#include "SimTruth.hpp"
#include "RobotXml.hpp"
#include "SimWorld.hpp"
#include "WorldSetup.hpp"
#include "perception/kinematics/Kinematics.hpp"
#include "perception/vision/Vision.hpp"
#include "types/body.hpp"
#include "utils/options.hpp"

namespace fs = std::filesystem;
using kinematics::CameraGeometry;
using kinematics::Point3;

namespace {

constexpr int NUM_OTHERS = 3;            // robots besides the observer
constexpr float ROBOT_RADIUS = 150;      // mm: a standing Nao as an occluding cylinder
constexpr float ROBOT_HEIGHT = 580;      // mm: its head's top
constexpr float POST_HEIGHT = 800;       // mm (FieldGeometry::goalPostHeight)

struct Cylinder {
  float x, y, r, h;
  int robot;  // -1: a post
};

// True if the segment from the camera `c` to `p` (world, mm) passes through a cylinder other
// than robot `except`, before reaching p.
bool blocked(const Point3& c, const Point3& p, const std::vector<Cylinder>& cyl, int except, float pad) {
  const float dx = p.x - c.x, dy = p.y - c.y, len2 = dx * dx + dy * dy;
  for (const Cylinder& k : cyl) {
    if (k.robot >= 0 && k.robot == except) continue;
    float t = len2 > 0 ? ((k.x - c.x) * dx + (k.y - c.y) * dy) / len2 : 0;
    t = std::clamp(t, 0.0f, 1.0f);
    if (t > 0.97f) continue;  // at or beyond the target: not in front of it
    const float qx = c.x + t * dx - k.x, qy = c.y + t * dy - k.y;
    const float z = c.z + t * (p.z - c.z);
    if (qx * qx + qy * qy < (k.r + pad) * (k.r + pad) && z >= 0 && z <= k.h) return true;
  }
  return false;
}

// The 2010 field's line centres (FieldGeometry: outer edge to outer edge, so a line's centre
// lies half a line width inside each dimension), as straight segments and the centre circle.
struct Segment {
  float x0, y0, x1, y1;
};
struct FieldLines {
  std::vector<Segment> segs;
  float circleR = 0, cross = 0, crossSize = 0;
  float distance(float x, float y) const {
    float d = std::abs(std::hypot(x, y) - circleR);
    for (const Segment& s : segs) {
      const float dx = s.x1 - s.x0, dy = s.y1 - s.y0, l2 = dx * dx + dy * dy;
      const float t = std::clamp(((x - s.x0) * dx + (y - s.y0) * dy) / l2, 0.0f, 1.0f);
      d = std::min(d, std::hypot(x - s.x0 - t * dx, y - s.y0 - t * dy));
    }
    for (float sx : {-cross, cross}) d = std::min(d, std::hypot(x - sx, y) - crossSize);
    return d;
  }
};

FieldLines fieldLines(const sim::FieldGeometry& f) {
  FieldLines l;
  const float h = f.lineWidth / 2, X = f.length / 2 - h, Y = f.width / 2 - h;
  l.segs = {{-X, -Y, X, -Y}, {-X, Y, X, Y}, {-X, -Y, -X, Y}, {X, -Y, X, Y}, {0, -Y, 0, Y}};
  const float bx = f.length / 2 - f.goalBoxLength + h, by = f.goalBoxWidth / 2 - h;
  for (float s : {-1.0f, 1.0f}) {
    l.segs.push_back({s * bx, -by, s * bx, by});
    l.segs.push_back({s * bx, -by, s * X, -by});
    l.segs.push_back({s * bx, by, s * X, by});
  }
  l.circleR = f.centreCircleDiameter / 2 - h;
  l.cross = f.penaltyCrossX;
  l.crossSize = f.penaltyCrossSize;
  return l;
}

struct Writer {
  std::ostringstream labels, samples, robots;
  struct Disc {
    float u, v, r;
  };
  std::vector<Disc> frameDiscs;  // this frame's, for the overlay
  void disc(const std::string& frame, const char* colour, float u, float v, float r) {
    samples << frame << ' ' << colour << " circle " << std::lround(u) << ' ' << std::lround(v) << ' '
            << std::max(1L, std::lround(r)) << '\n';
    frameDiscs.push_back({u, v, std::max(1.0f, std::round(r))});
  }
};

// A goal post: colour and side as seen from the field facing that goal (§4.15.4).
struct Post {
  float x, y;
  vision::Colour colour;
  vision::PostSide side;
};
// The four posts.
std::vector<Post> goalPosts(const sim::FieldGeometry& F) {
  std::vector<Post> posts;
  for (float sx : {-1.0f, 1.0f}) {
    const bool yellow = (sx > 0) == F.yellowGoalAtPositiveX;
    for (float sy : {-1.0f, 1.0f}) {
      // Facing +x the left post is at +y; facing -x it is at -y.
      const bool left = (sy > 0) == (sx > 0);
      posts.push_back({sx * F.goalPostX(), sy * F.goalWidth / 2, yellow ? vision::Yellow : vision::Blue,
                       left ? vision::PostSide::Left : vision::PostSide::Right});
    }
  }
  return posts;
}

// Placement `pi`: the observer (robot 0) on the field facing a goal (posts in view) or
// anywhere, its head turned, the ball in front of one camera, the other robots clear of both.
void placeRandomly(sim::SimWorld& world, std::mt19937& rng, int pi, double fieldX, double fieldY) {
  auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  const double ox = U(-fieldX + 300, fieldX - 300), oy = U(-fieldY + 300, fieldY - 300);
  const double gx = (pi % 2 ? 1 : -1) * fieldX;
  const double theta = pi % 3 == 2 ? U(-M_PI, M_PI) : std::atan2(-oy, gx - ox) + U(-0.6, 0.6);
  JointValues pose = sim::standPose(1.0f);
  const double yaw = U(-0.6, 0.6), pitch = U(-0.25, 0.35);
  pose.angles[body::Joints::HeadYaw] = static_cast<float>(yaw);
  pose.angles[body::Joints::HeadPitch] = static_cast<float>(pitch);
  // The ball in front of one camera: near for the bottom one, out to 3.5 m for the top.
  const bool forBottom = pi % 2 == 0;
  const double bd = forBottom ? U(150, 1100) : U(400, 3500);
  const double bb = theta + yaw + U(-0.4, 0.4);
  const double bx = std::clamp(ox + bd * std::cos(bb), -fieldX - 300, fieldX + 300);
  const double by = std::clamp(oy + bd * std::sin(bb), -fieldY - 300, fieldY + 300);
  world.placeBall(bx, by);
  world.placeRobot(0, ox, oy, theta, pose);
  for (int j = 1; j <= NUM_OTHERS; ++j) {
    double x = 0, y = 0;
    for (int tries = 0; tries < 50; ++tries) {
      x = U(-fieldX, fieldX), y = U(-fieldY, fieldY);
      if (std::hypot(x - ox, y - oy) > 500 && std::hypot(x - bx, y - by) > 350) break;
    }
    world.placeRobot(j, x, y, U(-M_PI, M_PI), sim::standPose(1.0f));
  }
}

bool startsWith(const std::string& str, const std::string& prefix) { return str.rfind(prefix, 0) == 0; }

// One camera frame labelled from the ground truth, projected through that camera's true
// geometry (§4.3-4.6), and its colour samples; the parts run in the order below, which the
// labels and samples files keep.
struct FrameLabeller {
  sim::SimWorld& world;
  std::mt19937& rng;
  const sim::FieldGeometry& F;
  const FieldLines& lines;
  const std::vector<Post>& posts;
  const sim::GroundTruthFrame& gt;
  const sim::ObjectTruth& ball;
  const std::vector<Cylinder>& cyl;  // what hides things: the other robots and the posts
  const AbsCoord& me;                // the observer on the field
  const sim::CameraPose& cp;
  const CameraGeometry& g;
  const std::string& name;
  Writer& wr;
  vision::tools::SimFrameTruth& t;
  int W, H;
  float ballR;
  double fieldX, fieldY;
  Point3 camW;  // the camera in the world, mm

  auto project(float x, float y, float z) const { return g.robotToPixel(kinematics::fieldToRobot(me, {x, y, z})); }
  bool inImage(const kinematics::Pixel& p, float m) const {
    return p.u >= m && p.v >= m && p.u <= static_cast<float>(W - 1) - m && p.v <= static_cast<float>(H - 1) - m;
  }
  bool onBody(float u, float v) const {
    const int ui = std::clamp(static_cast<int>(std::lround(u)), 0, W - 1);
    return v >= static_cast<float>(g.bodyRow[static_cast<std::size_t>(ui)]) - 2;
  }
  float camDist(float x, float y, float z) const { return std::sqrt((x - camW.x) * (x - camW.x) + (y - camW.y) * (y - camW.y) + (z - camW.z) * (z - camW.z)); }
  double U(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

  // A sample disc is kept only if MuJoCo's ray through its centre and its rim's four
  // extreme pixels first meets a geom of the expected object (ground truth: a robot's
  // arm in front of its band, the ball before a line, is not sampled as band or line).
  template <typename Expected>
  void sample(const char* colour, float u, float v, float r, Expected expected, int expectedGeom = -1) {
    const mjModel* mm = world.model();
    const mjData* md = world.data();
    const float cs = std::cos(me.theta), sn = std::sin(me.theta);
    const mjtNum from[3] = {cp.position[0], cp.position[1], cp.position[2]};
    for (int k = 0; k < 5; ++k) {
      const float pu = u + (k == 1 ? r : k == 2 ? -r : 0), pv = v + (k == 3 ? r : k == 4 ? -r : 0);
      const Point3 d = g.pixelToRay(pu, pv);
      const mjtNum dir[3] = {cs * d.x - sn * d.y, sn * d.x + cs * d.y, d.z};
      int geom = -1;
      if (mj_ray(mm, md, from, dir, nullptr, 1, -1, &geom) < 0 || geom < 0) return;
      if (expectedGeom >= 0 && geom != expectedGeom) return;
      const char* gname = mj_id2name(mm, mjOBJ_GEOM, geom);
      if (!gname || !expected(std::string(gname))) return;
    }
    wr.disc(name, colour, u, v, r);
  }

  void labelBall() {
    // The ball: a whole one wholly inside the image, not behind a robot or a post and not
    // on the robot's own body; `partial` cut by the border; `none` out of view.
    const Point3 bw{static_cast<float>(ball.x), static_cast<float>(ball.y), static_cast<float>(ball.z)};
    const auto bp = project(bw.x, bw.y, bw.z);
    const Point3 brr = kinematics::fieldToRobot(me, bw);
    t.ballDistanceMm = std::hypot(brr.x, brr.y);
    const float D = camDist(bw.x, bw.y, bw.z);
    using B = vision::tools::FrameLabels::Ball;
    B kind = B::None;
    float r = 0;
    if (bp) {
      r = g.focalPx * ballR / std::sqrt(std::max(D * D - ballR * ballR, 1.0f));
      const bool touches = bp->u + r >= 0 && bp->u - r <= static_cast<float>(W - 1) && bp->v + r >= 0 &&
                           bp->v - r <= static_cast<float>(H - 1);
      const bool whole = bp->u - r >= 1 && bp->u + r <= static_cast<float>(W - 2) && bp->v - r >= 1 &&
                         bp->v + r <= static_cast<float>(H - 2);
      bool hidden = blocked(camW, bw, cyl, -2, ballR) || blocked(camW, {bw.x, bw.y, bw.z + ballR}, cyl, -2, 0);
      for (float du = -r; du <= r && !hidden; du += std::max(1.0f, r / 4)) hidden = onBody(bp->u + du, bp->v + r);
      if (touches) kind = hidden ? B::Ignore : whole ? B::Whole : B::Partial;
      // Behind something but out of the image anyway stays `none`.
      if (kind == B::Whole && r < 1.5f) kind = B::Ignore;  // a dot: no detector's business
    }
    t.labels.ball = kind;
    if (kind == B::Whole) {
      t.labels.ballU = bp->u, t.labels.ballV = bp->v, t.labels.ballR = r;
      wr.labels << name << " ball " << bp->u << ' ' << bp->v << ' ' << r << '\n';
      if (r >= 3) sample("orange", bp->u, bp->v, 0.6f * r, [](const std::string& n) { return n == "ball"; });
    } else {
      wr.labels << name << " ball " << (kind == B::Partial ? "partial" : kind == B::Ignore ? "ignore" : "none") << '\n';
    }
  }

  void labelPosts() {
    // Posts: judged when every post in view shows its base inside the image, unhidden.
    bool judged = true;
    std::vector<vision::tools::FrameLabels::Post> seen;
    for (const Post& p : posts) {
      const float ddx = camW.x - p.x, ddy = camW.y - p.y, dl = std::hypot(ddx, ddy);
      const float fx = p.x + F.goalPostDiameter / 2 * ddx / dl, fy = p.y + F.goalPostDiameter / 2 * ddy / dl;
      const auto base = project(fx, fy, 0), top = project(p.x, p.y, POST_HEIGHT), mid = project(p.x, p.y, POST_HEIGHT / 2);
      const float halfW = g.focalPx * F.goalPostDiameter / 2 / std::max(dl, 1.0f);
      bool inView = false;
      if (base && top) {
        inView = std::max(base->u, top->u) + halfW >= 0 && std::min(base->u, top->u) - halfW <= static_cast<float>(W - 1) &&
                 std::max(base->v, top->v) >= 0 && std::min(base->v, top->v) <= static_cast<float>(H - 1);
      } else if (base || top || mid) {
        judged = false;  // a post running out of the camera's front: not judged
      }
      if (!inView) continue;
      const bool hidden = blocked(camW, {fx, fy, 10}, cyl, -2, 0) || blocked(camW, {p.x, p.y, POST_HEIGHT / 2}, cyl, -2, 0);
      if (hidden || !inImage(*base, 4) || onBody(base->u, base->v)) {
        judged = false;
        continue;
      }
      seen.push_back({p.colour, p.side, base->u, base->v});
    }
    // Goal colour samples: each post low, middle and high, and along the crossbar
    // (its shading differs from the posts', and a lone post's side is read from it).
    for (const Post& p : posts) {
      const char* gc = p.colour == vision::Blue ? "blue" : "yellow";
      const std::string goalGeom = std::string("goal_") + gc + "_";
      auto isGoal = [&](const std::string& n) {
        return startsWith(n, goalGeom) && n.find("_ground") == std::string::npos &&
               n.find("_strut") == std::string::npos && n.find("_back") == std::string::npos;
      };
      for (float z : {150.0f, 400.0f, 650.0f}) {
        const auto c = project(p.x, p.y, z);
        const float hw = g.focalPx * F.goalPostDiameter / 2 / std::max(camDist(p.x, p.y, z), 1.0f);
        if (c && inImage(*c, hw + 1) && hw >= 2 && !onBody(c->u, c->v) && !blocked(camW, {p.x, p.y, z}, cyl, -2, 0))
          sample(gc, c->u, c->v, 0.4f * hw, isGoal);
      }
      if (p.y > 0) continue;  // one crossbar a goal
      const float zb = F.goalPostHeight - F.goalBarDiameter / 2;
      for (float y = -F.goalWidth / 2 + 150; y < F.goalWidth / 2 - 100; y += 200) {
        const auto c = project(p.x, y, zb);
        const float hw = g.focalPx * F.goalBarDiameter / 2 / std::max(camDist(p.x, y, zb), 1.0f);
        if (c && inImage(*c, hw + 1) && hw >= 2.5f && !onBody(c->u, c->v) && !blocked(camW, {p.x, y, zb}, cyl, -2, 0))
          sample(gc, c->u, c->v, 0.4f * hw, isGoal);
      }
    }
    if (judged) {
      t.labels.postsJudged = true;
      t.labels.posts = seen;
      if (seen.empty()) wr.labels << name << " posts none\n";
      for (const auto& p : seen)
        wr.labels << name << " post " << (p.colour == vision::Blue ? "blue" : "yellow") << ' '
                  << (p.side == vision::PostSide::Left ? "left" : "right") << ' ' << p.u << ' ' << p.v << '\n';
    }
  }

  void labelFieldEdge() {
    // The field edge (§4.10): the carpet's edge against the floor. Labelled when exactly
    // one of its four sides is in view and crosses the whole image (a corner in view
    // would need two lines; the evaluator's label is one).
    const float CX = fieldX + F.borderLength, CY = fieldY + F.borderWidth;
    const float corners[5][2] = {{-CX, -CY}, {CX, -CY}, {CX, CY}, {-CX, CY}, {-CX, -CY}};
    int sidesInView = 0;
    kinematics::Pixel first{}, last{};
    bool spans = false;
    for (int k = 0; k < 4; ++k) {
      std::vector<kinematics::Pixel> in;
      for (int i = 0; i <= 400; ++i) {
        const float along = static_cast<float>(i) / 400;
        const auto px = project(corners[k][0] + along * (corners[k + 1][0] - corners[k][0]),
                                corners[k][1] + along * (corners[k + 1][1] - corners[k][1]), 0);
        if (px && inImage(*px, 0)) in.push_back(*px);
      }
      if (in.empty()) continue;
      ++sidesInView;
      auto byU = [](const kinematics::Pixel& l, const kinematics::Pixel& r) { return l.u < r.u; };
      const auto lo = std::min_element(in.begin(), in.end(), byU);
      const auto hi = std::max_element(in.begin(), in.end(), byU);
      first = *lo, last = *hi;
      spans = lo->u < 8 && hi->u > static_cast<float>(W - 9);
    }
    if (sidesInView == 1 && spans) {
      t.labels.edge = std::array<float, 4>{first.u, first.v, last.u, last.v};
      wr.labels << name << " edge " << first.u << ' ' << first.v << ' ' << last.u << ' ' << last.v << '\n';
    }
  }

  void labelRobots() {
    // Robots: feet and head top in the image; judged if nothing stands in front.
    for (int j = 1; j <= NUM_OTHERS; ++j) {
      const sim::ObjectTruth& r = *gt.find("robot" + std::to_string(j));
      const auto feet = project(static_cast<float>(r.x), static_cast<float>(r.y), 0);
      const auto top = project(static_cast<float>(r.x), static_cast<float>(r.y), ROBOT_HEIGHT);
      if (!feet || !top) continue;
      if (feet->u < -40 || feet->u > static_cast<float>(W + 40) || top->v > static_cast<float>(H - 1) || feet->v < 0) continue;
      vision::tools::TruthRobot tr;
      tr.team = j % 2 ? vision::Blue : vision::Red;  // kickOffSetups: red at even indices
      tr.u = feet->u, tr.vFeet = feet->v, tr.vTop = top->v;
      const Point3 rr = kinematics::fieldToRobot(me, {static_cast<float>(r.x), static_cast<float>(r.y), 0});
      tr.distanceMm = std::hypot(rr.x, rr.y);
      tr.judged = inImage(*feet, 2) && top->v >= 0 && feet->u > 30 && feet->u < static_cast<float>(W - 31) &&
                  !blocked(camW, {static_cast<float>(r.x), static_cast<float>(r.y), 300}, cyl, j, 0) &&
                  !onBody(feet->u, feet->v);
      t.robots.push_back(tr);
      wr.robots << name << ' ' << (tr.team == vision::Red ? "red" : "blue") << ' ' << tr.u << ' ' << tr.vFeet << ' '
                << tr.vTop << ' ' << tr.distanceMm << ' ' << (tr.judged ? "judged" : "not-judged") << '\n';
      // Colour samples on its band and chest, the faces towards the camera.
      const mjModel* m = world.model();
      const mjData* d = world.data();
      // White: every geom of its shell (material robot_body: head, chest, limbs, feet),
      // each at its centre, in the shading the camera sees it with.
      {
        const int firstBody = mj_name2id(m, mjOBJ_BODY, (sim::robotPrefix(j) + "torso").c_str());
        for (int gid = 0; gid < m->ngeom && firstBody >= 0; ++gid) {
          const char* bodyName = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[gid]);
          const int mat = m->geom_matid[gid];
          const char* matName = mat >= 0 ? mj_id2name(m, mjOBJ_MATERIAL, mat) : nullptr;
          if (!bodyName || !matName || std::string(matName) != "robot_body" ||
              std::string(bodyName).rfind(sim::robotPrefix(j), 0) != 0)
            continue;
          const Point3 c{static_cast<float>(d->geom_xpos[3 * gid] * 1000), static_cast<float>(d->geom_xpos[3 * gid + 1] * 1000),
                         static_cast<float>(d->geom_xpos[3 * gid + 2] * 1000)};
          const double* sz = m->geom_size + 3 * gid;
          const float half = static_cast<float>((m->geom_type[gid] == mjGEOM_BOX ? std::min({sz[0], sz[1], sz[2]}) : sz[0]) * 1000);
          const auto cpx = project(c.x, c.y, c.z);
          const float pr = g.focalPx * half / std::max(camDist(c.x, c.y, c.z), 1.0f);
          if (!cpx || pr < 3 || !inImage(*cpx, pr + 2) || onBody(cpx->u, cpx->v)) continue;
          sample("white", cpx->u, cpx->v, 0.4f * pr, [&](const std::string&) { return true; }, gid);
        }
      }
      for (const char* part : {"band", "chest"}) {
        if (std::string(part) == "chest") continue;  // sampled with the shell above
        const int id = mj_name2id(m, mjOBJ_GEOM, (sim::robotPrefix(j) + part).c_str());
        if (id < 0) continue;
        const double* gp = d->geom_xpos + 3 * id;
        const double* gm = d->geom_xmat + 9 * id;
        const double* sz = m->geom_size + 3 * id;
        // The box face whose normal points most towards the camera, and its centre.
        double best = -2;
        Point3 face{};
        float faceHalf = 0;
        for (int ax = 0; ax < 2; ++ax)
          for (double sgn : {-1.0, 1.0}) {
            const double nx = sgn * gm[ax], ny = sgn * gm[3 + ax], nz = sgn * gm[6 + ax];
            const double cx = gp[0] + nx * sz[ax], cy = gp[1] + ny * sz[ax], cz = gp[2] + nz * sz[ax];
            const double vx = camW.x / 1000 - cx, vy = camW.y / 1000 - cy, vz = camW.z / 1000 - cz;
            const double cosang = (nx * vx + ny * vy + nz * vz) / std::sqrt(vx * vx + vy * vy + vz * vz);
            if (cosang > best) {
              best = cosang;
              face = {static_cast<float>(cx * 1000), static_cast<float>(cy * 1000), static_cast<float>(cz * 1000)};
              faceHalf = static_cast<float>(std::min(sz[2], sz[1 - ax]) * 1000);
            }
          }
        if (best < 0.5) continue;
        const auto fp = project(face.x, face.y, face.z);
        const float pr = g.focalPx * faceHalf / std::max(camDist(face.x, face.y, face.z), 1.0f);
        if (!fp || !inImage(*fp, pr + 2) || pr < 2.5f || onBody(fp->u, fp->v) || blocked(camW, face, cyl, j, 0)) continue;
        const std::string geomName = sim::robotPrefix(j) + part;
        sample(std::string(part) == "chest" ? "white" : tr.team == vision::Red ? "red" : "blue", fp->u, fp->v, 0.4f * pr,
               [&](const std::string& n) { return n == geomName; });
      }
    }
  }

  void sampleGroundAndLines() {
    // Carpet away from every line, robot, post and the ball; line centres; the floor.
    for (int k = 0; k < 40; ++k) {
      const float x = static_cast<float>(me.x + U(-4000, 4000)), y = static_cast<float>(me.y + U(-4000, 4000));
      const bool carpet = std::abs(x) < fieldX + F.borderLength - 150 && std::abs(y) < fieldY + F.borderWidth - 150;
      const bool floor = std::abs(x) > fieldX + F.borderLength + 200 || std::abs(y) > fieldY + F.borderWidth + 200;
      if (!carpet && !floor) continue;
      if (carpet && lines.distance(x, y) < F.lineWidth / 2 + 120) continue;
      if (std::hypot(x - ball.x, y - ball.y) < 120) continue;
      bool nearThing = false;
      for (const Cylinder& c : cyl) nearThing |= std::hypot(x - c.x, y - c.y) < c.r + (c.robot >= 0 ? 250 : 450);
      if (nearThing || blocked(camW, {x, y, 0}, cyl, -2, 20)) continue;
      const auto p = project(x, y, 0);
      if (!p) continue;
      const float r = std::clamp(g.focalPx * 40 / camDist(x, y, 0), 1.0f, 8.0f);
      if (!inImage(*p, r + 1) || onBody(p->u, p->v + r)) continue;
      const std::string ground = carpet ? "carpet" : "floor";
      sample(carpet ? "green" : "black", p->u, p->v, r, [&](const std::string& n) { return n == ground; });
    }
    for (const auto& s : lines.segs) {
      const float len = std::hypot(s.x1 - s.x0, s.y1 - s.y0), nx = -(s.y1 - s.y0) / len, ny = (s.x1 - s.x0) / len;
      for (float d = 150; d < len - 150; d += 350) {
        const float x = s.x0 + (s.x1 - s.x0) * d / len, y = s.y0 + (s.y1 - s.y0) * d / len;
        const float hw = F.lineWidth / 2;
        const auto p = project(x, y, 0), pa = project(x + nx * hw, y + ny * hw, 0), pb = project(x - nx * hw, y - ny * hw, 0);
        if (!p || !pa || !pb) continue;
        const float sep = std::hypot(pa->u - pb->u, pa->v - pb->v);
        if (sep < 6 || !inImage(*p, sep) || onBody(p->u, p->v + sep)) continue;
        if (blocked(camW, {x, y, 0}, cyl, -2, 20) || std::hypot(x - ball.x, y - ball.y) < 150) continue;
        sample("white", p->u, p->v, sep / 4,
               [&](const std::string& n) { return startsWith(n, "line_") || startsWith(n, "circle_"); });
      }
    }
  }
};

// The frame, as the real frames are stored (an 8-bit grey PNG of the YUYV bytes), and with
// --overlays its labels and samples drawn; returns its path relative to `out`.
std::string writeFrame(sim::SimWorld& world, sim::Camera scam, int W, int H, const std::string& out,
                       const std::string& name, bool overlays, const Writer& wr,
                       const vision::tools::SimFrameTruth& t) {
  const sim::YuvFrame f = world.render(0, scam);
  if (f.width != W || f.height != H) throw std::runtime_error("render gave " + std::to_string(f.width) + "x" + std::to_string(f.height));
  cv::Mat raw(f.height, 2 * f.width, CV_8UC1, const_cast<std::uint8_t*>(f.yuyv.data()));
  const std::string rel = "frames/" + name + ".png";
  if (!cv::imwrite((fs::path(out) / rel).string(), raw)) throw std::runtime_error(out + "/" + rel + ": cannot write");
  if (overlays) {
    vision::YuvImage im;
    im.data = f.yuyv.data();
    im.width = f.width;
    im.height = f.height;
    im.strideBytes = 2 * f.width;
    cv::Mat bgr = vision::tools::toBgr(im);
    for (const auto& dc : wr.frameDiscs) cv::circle(bgr, {static_cast<int>(dc.u), static_cast<int>(dc.v)}, static_cast<int>(dc.r), {255, 0, 255}, 1);
    if (t.labels.ball == vision::tools::FrameLabels::Ball::Whole)
      cv::circle(bgr, {static_cast<int>(t.labels.ballU), static_cast<int>(t.labels.ballV)}, static_cast<int>(t.labels.ballR), {0, 255, 255}, 1);
    if (t.labels.edge) {
      const auto& e = *t.labels.edge;
      cv::line(bgr, {static_cast<int>(e[0]), static_cast<int>(e[1])}, {static_cast<int>(e[2]), static_cast<int>(e[3])}, {255, 128, 0}, 1);
    }
    for (const auto& p : t.labels.posts) cv::drawMarker(bgr, {static_cast<int>(p.u), static_cast<int>(p.v)}, {0, 0, 255}, cv::MARKER_CROSS, 12, 2);
    for (const auto& r : t.robots)
      cv::line(bgr, {static_cast<int>(r.u), static_cast<int>(r.vFeet)}, {static_cast<int>(r.u), static_cast<int>(r.vTop)},
               r.judged ? cv::Scalar(0, 255, 0) : cv::Scalar(0, 0, 128), 2);
    fs::create_directories(fs::path(out) / "truth");
    cv::imwrite((fs::path(out) / "truth" / (name + ".png")).string(), bgr);
  }
  return rel;
}

// The frame's meta.json entry (the layout of ../shared/data/bhuman2009): the camera pose vision
// is given and the joint angles.
nlohmann::json metaEntry(const std::string& rel, int frameNo, kinematics::Camera cam,
                         const kinematics::RigidTransform& camPose, const std::array<float, body::Joints::NUM>& q) {
  nlohmann::json e;
  e["frame"] = rel;
  e["image_timestamp_ms"] = frameNo * 33;
  e["joint_timestamp_ms"] = frameNo * 33;
  e["camera"] = cam == kinematics::Camera::Top ? "top" : "bottom";
  nlohmann::json rot = nlohmann::json::array();
  for (int i = 0; i < 3; ++i)
    rot.push_back({camPose.R[static_cast<std::size_t>(i)][0], camPose.R[static_cast<std::size_t>(i)][1],
                   camPose.R[static_cast<std::size_t>(i)][2]});
  e["camera_rotation"] = rot;
  e["camera_translation_mm"] = {camPose.t.x, camPose.t.y, camPose.t.z};
  nlohmann::json joints;
  for (std::size_t k = 0; k < body::Joints::NUM; ++k) joints[std::string(body::Joints::names[k])] = q[k];
  e["joints_rad"] = joints;
  return e;
}

// Vision over the frames just written, against the truth: the evaluator's figures and the
// simulator's own (ball distance by range, post sides, robots).
void evaluateVision(const std::string& tablePath, const std::string& out,
                    const std::vector<vision::tools::SimFrameTruth>& truths) {
  auto table = std::make_shared<const vision::ColourTable>(vision::ColourTable::load(tablePath));
  const auto frames = vision::tools::loadFrameSet(out);
  vision::Vision vis(table);
  std::map<std::string, vision::VisionFrame> dets;
  for (const auto& fr : frames) vis.process(fr.image(), *fr.geometry, dets[fr.name]);
  std::map<std::string, vision::tools::FrameLabels> labels;
  for (const auto& t : truths) labels[t.name] = t.labels;
  std::printf("%s%s", vision::tools::evaluate(labels, dets).report().c_str(),
              vision::tools::simReport(truths, dets).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  po::options_description desc("vision_sim --out DIR [options]");
  desc.add_options()("help,h", "this help")
      ("out", po::value<std::string>()->required(), "folder for frames/, meta.json, sim.labels, sim.samples, ...")
      ("placements", po::value<int>()->default_value(100), "placements of the robots and ball (1..5000)")
      ("seed", po::value<unsigned>()->default_value(1u), "random seed of the placements")
      ("config", po::value<std::string>(), "simulator config (default: the repository's)")
      ("table", po::value<std::string>(), "colour table: also run vision and print its figures")
      ("overlays", po::value<int>()->default_value(0), "1: write truth/NNNN.png with the labels drawn")
      ("geometry", po::value<std::string>()->default_value("truth"), "vision's camera pose: truth | kinematics");
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("vision_sim", argc, argv, desc, vm)) return *exit;
  std::map<std::string, std::string> a;  // the file names, by option
  for (const char* key : {"config", "table"})
    if (vm.count(key)) a[std::string("--") + key] = vm[key].as<std::string>();
  try {
    const int placements = vm["placements"].as<int>();
    const unsigned seed = vm["seed"].as<unsigned>();
    if (placements < 1 || placements > 5000) throw std::runtime_error("--placements must be 1..5000");
    const std::string out = vm["out"].as<std::string>();
    const bool overlays = vm["overlays"].as<int>() != 0;
    const std::string geometryFrom = vm["geometry"].as<std::string>();
    if (geometryFrom != "truth" && geometryFrom != "kinematics")
      throw std::runtime_error("--geometry must be truth or kinematics, not \"" + geometryFrom + "\"");
    fs::create_directories(fs::path(out) / "frames");
    const sim::SimConfig config =
        sim::loadSimulatorConfig(a.count("--config") ? a["--config"] : sim::defaultConfigPath());
    const sim::FieldGeometry& F = config.field;
    const FieldLines lines = fieldLines(F);
    sim::SimWorld world(config, sim::kickOffSetups(1 + NUM_OTHERS));
    const int W = config.camera.width, H = config.camera.height;
    const float ballR = config.ball.radius;

    const std::vector<Post> posts = goalPosts(F);

    std::mt19937 rng(seed);
    const double fieldX = F.length / 2, fieldY = F.width / 2;
    kinematics::Kinematics kin;
    Writer wr;
    nlohmann::json meta = nlohmann::json::array();
    std::vector<vision::tools::SimFrameTruth> truths;
    wr.labels << "# Labels from the simulator's ground truth (vision_sim --placements " << placements << " --seed "
              << seed << "), camera pixels.\n";
    wr.samples << "# Colour samples from the simulator's ground truth (vision_sim --placements " << placements
               << " --seed " << seed << ").\n";
    int frameNo = 0;
    for (int pi = 0; pi < placements; ++pi) {
      placeRandomly(world, rng, pi, fieldX, fieldY);
      const sim::GroundTruthFrame gt = world.groundTruth();
      const sim::ObjectTruth& o0 = *gt.find("robot0");
      const AbsCoord me{static_cast<float>(o0.x), static_cast<float>(o0.y), static_cast<float>(o0.heading), {}};
      const sim::ObjectTruth& ball = *gt.find("ball");
      std::vector<Cylinder> cyl;
      for (int j = 1; j <= NUM_OTHERS; ++j) {
        const sim::ObjectTruth& r = *gt.find("robot" + std::to_string(j));
        cyl.push_back({static_cast<float>(r.x), static_cast<float>(r.y), ROBOT_RADIUS, ROBOT_HEIGHT, j});
      }
      for (const Post& p : posts) cyl.push_back({p.x, p.y, F.goalPostDiameter / 2, POST_HEIGHT, -1});
      std::array<float, body::Joints::NUM> q{};
      const SensorValues& sv = world.sensors(0);
      for (std::size_t k = 0; k < q.size(); ++k) q[k] = sv.jointAngles[k];
      kinematics::RobotGeometry rg;
      kin.update(q, kinematics::SupportFoot::Left, rg);

      for (sim::Camera scam : {sim::Camera::Top, sim::Camera::Bottom}) {
        const kinematics::Camera cam = scam == sim::Camera::Top ? kinematics::Camera::Top : kinematics::Camera::Bottom;
        const sim::CameraPose cp = world.cameraPose(0, scam);
        CameraGeometry g = vision::tools::cameraGeometryFromSim(cp, me, cam);
        g.bodyRow = rg.cameraOf(cam).bodyRow;
        const Point3 camW{static_cast<float>(cp.position[0] * 1000), static_cast<float>(cp.position[1] * 1000),
                          static_cast<float>(cp.position[2] * 1000)};
        char nameBuf[16];
        std::snprintf(nameBuf, sizeof nameBuf, "%04d", frameNo++);
        const std::string name = nameBuf;
        vision::tools::SimFrameTruth t;
        t.name = name;
        t.camera = cam;
        wr.frameDiscs.clear();
        FrameLabeller label{world, rng, F, lines, posts, gt, ball, cyl, me, cp, g, name, wr, t, W, H, ballR, fieldX, fieldY, camW};
        label.labelBall();
        label.labelPosts();
        label.labelFieldEdge();
        label.labelRobots();
        label.sampleGroundAndLines();
        const std::string rel = writeFrame(world, scam, W, H, out, name, overlays, wr, t);
        meta.push_back(metaEntry(rel, frameNo, cam, geometryFrom == "truth" ? g.cameraToRobot : rg.cameraOf(cam).cameraToRobot, q));
        truths.push_back(std::move(t));
      }
    }
    std::ofstream(fs::path(out) / "meta.json") << meta.dump(1) << '\n';
    std::ofstream(fs::path(out) / "sim.labels") << wr.labels.str();
    std::ofstream(fs::path(out) / "sim.samples") << wr.samples.str();
    std::ofstream(fs::path(out) / "robots.txt") << "# <frame> <team> <feet u> <feet v> <head top v> <distance mm> judged|not-judged\n"
                                                << wr.robots.str();
    std::printf("vision_sim: %d placements, %d frames (top and bottom camera) in %s\n", placements, frameNo, out.c_str());

    if (a.count("--table")) evaluateVision(a["--table"], out, truths);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vision_sim: %s\n", e.what());
    return 1;
  }
  return 0;
}
