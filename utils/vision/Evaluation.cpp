#include "Evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>
#include "utils/ReadFile.hpp"

namespace vision::tools {

namespace {

// The value a label word stands for among `names` (a post's side, a robot's band); none if it
// is not one of them.
template <typename E>
std::optional<E> named(const std::string& word, std::initializer_list<std::pair<std::string_view, E>> names) {
  for (const auto& [name, value] : names)
    if (word == name) return value;
  return std::nullopt;
}

}  // namespace

std::map<std::string, FrameLabels> loadLabels(const std::string& path) {
  std::istringstream in = rsfile::openFile(path, rsfile::kTextDataMaxBytes, "labels");
  std::map<std::string, FrameLabels> out;
  std::string line;
  int n = 0, heldFirst = -1, heldLast = -1;
  while (std::getline(in, line)) {
    ++n;
    if (const auto h = line.find('#'); h != std::string::npos) line.resize(h);
    std::istringstream ss(line);
    std::string frame, kind;
    if (!(ss >> frame)) continue;
    auto fail = [&](const std::string& what) { throw std::runtime_error(path + ":" + std::to_string(n) + ": " + what); };
    if (frame == "held-out") {
      // `held-out <first> <last>`: frames named by these numbers (inclusive) are held out.
      std::string extra;
      if (!(ss >> heldFirst >> heldLast) || heldFirst < 0 || heldLast < heldFirst || (ss >> extra))
        fail("held-out needs first and last frame numbers, first <= last");
      continue;
    }
    if (!(ss >> kind)) fail("expected a label kind after the frame");
    FrameLabels& f = out[frame];
    if (kind == "ball") {
      std::string a;
      if (!(ss >> a)) fail("ball needs u v r, partial, none or ignore");
      if (a == "partial") f.ball = FrameLabels::Ball::Partial;
      else if (a == "none") f.ball = FrameLabels::Ball::None;
      else if (a == "ignore") f.ball = FrameLabels::Ball::Ignore;
      else {
        try {
          f.ballU = std::stof(a);
        } catch (const std::exception&) {
          fail("ball: \"" + a + "\" is not a number, partial, none or ignore");
        }
        if (!(ss >> f.ballV >> f.ballR) || f.ballR <= 0) fail("ball needs u v radius > 0");
        f.ball = FrameLabels::Ball::Whole;
      }
    } else if (kind == "post") {
      std::string colour, side;
      FrameLabels::Post p{};
      if (!(ss >> colour >> side >> p.u >> p.v)) fail("post needs colour side u v");
      const auto c = colourFromName(colour);
      if (!c || (*c != Blue && *c != Yellow)) fail("post colour must be blue or yellow");
      p.colour = *c;
      const auto s = named<PostSide>(side, {{"left", PostSide::Left}, {"right", PostSide::Right},
                                            {"either", PostSide::Either}});
      if (!s) fail("post side must be left, right or either");
      p.side = *s;
      f.posts.push_back(p);
      f.postsJudged = true;
    } else if (kind == "edge") {
      std::array<float, 4> e{};
      if (!(ss >> e[0] >> e[1] >> e[2] >> e[3]) || e[0] == e[2]) fail("edge needs u0 v0 u1 v1 with u0 != u1");
      f.edge = e;
    } else if (kind == "robot") {
      FrameLabels::Robot r{};
      std::string band;
      if (!(ss >> r.u0 >> r.v0 >> r.u1 >> r.v1 >> band)) fail("robot needs u0 v0 u1 v1 band");
      if (r.u1 < r.u0 || r.v1 < r.v0) fail("robot box needs u0 <= u1 and v0 <= v1");
      using Band = FrameLabels::Robot::Band;
      const auto b = named<Band>(band, {{"red", Band::Red}, {"blue", Band::Blue}, {"none", Band::None},
                                        {"ignore", Band::Ignore}});
      if (!b) fail("robot band must be red, blue, none or ignore");
      r.band = *b;
      f.robots.push_back(r);
      f.robotsJudged = true;
    } else if (kind == "posts" || kind == "robots") {  // judged, and there are none
      std::string a;
      if (!(ss >> a) || a != "none") fail("expected \"" + kind + " none\"");
      (kind == "posts" ? f.postsJudged : f.robotsJudged) = true;
    } else {
      fail("unknown label kind \"" + kind + "\"");
    }
    std::string extra;
    if (ss >> extra) fail("unexpected \"" + extra + "\"");
  }
  if (heldFirst >= 0)
    for (auto& [name, f] : out) {
      int k = -1;
      try {
        std::size_t used = 0;
        k = std::stoi(name, &used);
        if (used != name.size()) k = -1;
      } catch (const std::exception&) {
      }
      f.heldOut = k >= heldFirst && k <= heldLast;
    }
  return out;
}

std::map<std::string, FrameLabels> selectBlock(const std::map<std::string, FrameLabels>& labels, bool heldOut) {
  std::map<std::string, FrameLabels> out;
  for (const auto& [name, f] : labels)
    if (f.heldOut == heldOut) out.emplace(name, f);
  return out;
}

Evaluation evaluate(const std::map<std::string, FrameLabels>& labels,
                    const std::map<std::string, VisionFrame>& dets, int width) {
  Evaluation e;
  for (const auto& [name, L] : labels) {
    const auto it = dets.find(name);
    if (it == dets.end()) continue;
    const VisionFrame& d = it->second;
    using B = FrameLabels::Ball;
    if (L.ball == B::Whole) {
      ++e.wholeFrames;
      if (d.ballSeen) {
        const float err = std::hypot(d.ball.centreU - L.ballU, d.ball.centreV - L.ballV);
        if (err <= std::max(L.ballR, 4.0f)) {
          ++e.wholeFound;
          e.centreErrors.push_back(err);
          e.radiusErrors.push_back(std::abs(d.ball.radiusPx - L.ballR));
          if (d.ball.radiusDistanceMm <= 0) ++e.radiusDistanceZero;
          else if (d.ball.rr.distance > 0)
            e.radiusDistanceErrors.push_back(100.0f * std::abs(d.ball.radiusDistanceMm - d.ball.rr.distance) /
                                             d.ball.rr.distance);
        } else {
          ++e.misplaced;
        }
      }
    } else if (L.ball == B::None) {
      ++e.noneFrames;
      e.falsePositives += d.ballSeen;
    }
    if (L.postsJudged) {
      e.labelledPosts += static_cast<int>(L.posts.size());
      e.postsReported += d.numPosts;
      std::vector<bool> used(L.posts.size(), false);
      for (int i = 0; i < d.numPosts; ++i) {
        const PostDetection& p = d.posts[static_cast<std::size_t>(i)];
        const float u = 0.5f * static_cast<float>(p.box.left + p.box.right), v = static_cast<float>(p.box.bottom);
        int best = -1;
        float bestErr = 30;  // px: a base further than this is another post
        for (std::size_t k = 0; k < L.posts.size(); ++k) {
          if (used[k] || L.posts[k].colour != p.colour) continue;
          const float err = std::hypot(u - L.posts[k].u, v - L.posts[k].v);
          if (err < bestErr) bestErr = err, best = static_cast<int>(k);
        }
        if (best < 0) continue;
        used[static_cast<std::size_t>(best)] = true;
        ++e.postsMatched;
        e.postErrors.push_back(bestErr);
        e.sidesRight += p.side == L.posts[static_cast<std::size_t>(best)].side;
      }
      e.postsFound = e.postsMatched;
    }
    if (L.edge) {
      ++e.edgeFrames;
      if (d.numEdges > 0) {
        ++e.edgeFound;
        const auto& l = *L.edge;
        float sum = 0;
        int n = 0;
        for (int u = 0; u < width; u += 8) {
          const float lv = l[1] + (l[3] - l[1]) * (static_cast<float>(u) - l[0]) / (l[2] - l[0]);
          float dv = -1e9f;
          for (int k = 0; k < d.numEdges; ++k) {
            const auto& g = d.edges[static_cast<std::size_t>(k)];
            dv = std::max(dv, -(g.t1 * static_cast<float>(u) + g.t3) / g.t2);
          }
          sum += std::abs(dv - lv);
          ++n;
        }
        e.edgeErrors.push_back(sum / static_cast<float>(n));
      }
    }
    if (L.robotsJudged) {
      using Band = FrameLabels::Robot::Band;
      ++e.robotFrames;
      std::vector<bool> used(L.robots.size(), false);
      for (const auto& r : L.robots) e.labelledRobots += r.band != Band::Ignore;
      e.robotsReported += d.numRobots;
      for (int i = 0; i < d.numRobots; ++i) {
        const RobotDetection& rd = d.robots[static_cast<std::size_t>(i)];
        const float u = 0.5f * static_cast<float>(rd.box.left + rd.box.right);
        const float v = 0.5f * static_cast<float>(rd.box.top + rd.box.bottom);
        auto inside = [&](const FrameLabels::Robot& r, float grow) {
          const float gw = grow * (r.u1 - r.u0), gh = grow * (r.v1 - r.v0);
          return u >= r.u0 - gw && u <= r.u1 + gw && v >= r.v0 - gh && v <= r.v1 + gh;
        };
        int match = -1;
        bool ignored = false, beside = false;
        for (std::size_t k = 0; k < L.robots.size(); ++k) {
          const auto& r = L.robots[k];
          if (!inside(r, 0)) {
            beside |= r.band != Band::Ignore && inside(r, 0.5f);
            continue;
          }
          if (r.band == Band::Ignore) ignored = true;
          else if (!used[k] && match < 0) match = static_cast<int>(k);
        }
        if (match >= 0) {
          used[static_cast<std::size_t>(match)] = true;
          ++e.robotsFound;
          const Band b = L.robots[static_cast<std::size_t>(match)].band;
          if (b == Band::Red || b == Band::Blue) {
            ++e.bandLabelled;
            e.bandRight += (b == Band::Red) == (rd.team == Red);
          }
        } else if (ignored) {
          ++e.robotsIgnored;
        } else {
          ++e.robotsFalse;
          e.robotsBeside += beside;
        }
      }
    }
  }
  return e;
}

namespace {
std::string stats(std::vector<float> v, const char* unit) {
  if (v.empty()) return "n/a";
  std::sort(v.begin(), v.end());
  double mean = 0;
  for (float x : v) mean += x;
  mean /= static_cast<double>(v.size());
  char buf[160];
  std::snprintf(buf, sizeof buf, "median %.2f%s, mean %.2f%s, p95 %.2f%s, max %.2f%s", v[v.size() / 2], unit, mean, unit,
                v[std::min(v.size() - 1, v.size() * 95 / 100)], unit, v.back(), unit);
  return buf;
}
double pct(int a, int b) { return b ? 100.0 * a / b : 0.0; }
}  // namespace

std::string Evaluation::report() const {
  char buf[1024];
  std::string s;
  int under2 = 0;
  for (float x : centreErrors) under2 += x < 2.0f;
  std::snprintf(buf, sizeof buf,
                "ball: recall %d/%d = %.1f%% (whole balls found), misplaced %d, false positives %d/%d ball-free frames\n"
                "      precision %.1f%%, centre error %s, under 2 px: %d/%zu\n"
                "      radius error %s\n"
                "      radius distance vs kinematic: %d at 0 mm, error %s\n",
                wholeFound, wholeFrames, pct(wholeFound, wholeFrames), misplaced, falsePositives, noneFrames,
                pct(wholeFound, wholeFound + misplaced + falsePositives), stats(centreErrors, " px").c_str(), under2,
                centreErrors.size(), stats(radiusErrors, " px").c_str(),
                radiusDistanceZero, stats(radiusDistanceErrors, "%").c_str());
  s += buf;
  std::snprintf(buf, sizeof buf,
                "posts: recall %d/%d = %.1f%%, precision %d/%d = %.1f%%, side right %d/%d, base error %s\n",
                postsMatched, labelledPosts, pct(postsMatched, labelledPosts), postsMatched, postsReported,
                pct(postsMatched, postsReported), sidesRight, postsMatched, stats(postErrors, " px").c_str());
  s += buf;
  std::snprintf(buf, sizeof buf, "field edge: found in %d/%d labelled frames, mean row error per frame %s\n", edgeFound,
                edgeFrames, stats(edgeErrors, " px").c_str());
  s += buf;
  if (robotFrames == 0) return s;  // no robot labels (the simulator's labels file)
  std::snprintf(buf, sizeof buf,
                "robots: recall %d/%d = %.1f%%, precision %d/%d = %.1f%% (%d false, %d of them beside a robot; "
                "%d in ignore boxes not counted), band right %d/%d, %d frames judged\n",
                robotsFound, labelledRobots, pct(robotsFound, labelledRobots), robotsFound,
                robotsReported - robotsIgnored, 100.0 * robotPrecision(), robotsFalse, robotsBeside, robotsIgnored,
                bandRight, bandLabelled, robotFrames);
  s += buf;
  return s;
}

}  // namespace vision::tools
