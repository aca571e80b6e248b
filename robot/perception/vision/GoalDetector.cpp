#include "perception/vision/GoalDetector.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace vision {

namespace {

constexpr int D = SALIENCY_DENSITY;

bool isGoal(Colour c, Colour goal) { return c == goal; }

struct Candidate {
  int u, v;  // camera pixels
};

int median(std::array<int, 8>& a, int n) {
  std::sort(a.begin(), a.begin() + n);
  return a[static_cast<std::size_t>(n / 2)];
}

// §4.15.2 one post's extent around a histogram candidate; false if it is not a post.
bool measurePost(const FullRes& img, Colour goal, const Candidate& c, const VisionParams& p,
                 PostDetection& post) {
  const int W = img.im.width, H = img.im.height, step = img.im.rowStep;
  const int v0 = c.v / step * step;
  // Bottom: 5 lines 4 px apart; find goal colour, then the first white/green or edge.
  int bottom = -1;
  bool bottomAtImageEdge = false;
  for (int k = -2; k <= 2; ++k) {
    const int u = std::clamp(c.u + 4 * k, 0, W - 1);
    int v = v0;
    while (v < H && !isGoal(img.colour(u, v), goal)) v += step;
    if (v >= H) continue;
    for (; v + step < H; v += step) {
      const Colour col = img.colour(u, v + step);
      if (col == White || col == Green || img.yuvDiff(u, v, u, v + step) > p.goalEdgeBottom) break;
    }
    if (v + step >= H) bottomAtImageEdge = true;
    bottom = std::max(bottom, v);
  }
  if (bottom < 0) return false;
  // Top: up to an edge (a larger threshold) if we start in the goal, else down to it.
  int top = H;
  bool topAtImageEdge = false;
  for (int k = -2; k <= 2; ++k) {
    const int u = std::clamp(c.u + 4 * k, 0, W - 1);
    int v = v0;
    if (isGoal(img.colour(u, v), goal)) {
      // Up to an edge; a JPEG-blurred top has no single strong step, so three pixels in a
      // row without goal colour end the scan too.
      int off = 0;
      while (v - step >= 0 && img.yuvDiff(u, v, u, v - step) <= p.goalEdgeTop) {
        v -= step;
        off = isGoal(img.colour(u, v), goal) ? 0 : off + 1;
        if (off >= 3) break;
      }
      v += off * step;
      if (v - step < 0) topAtImageEdge = true;
    } else {
      while (v < bottom && !isGoal(img.colour(u, v), goal)) v += step;
      if (v >= bottom) continue;
    }
    top = std::min(top, v);
  }
  if (top >= bottom) return false;
  // Sides: lines in the middle half of the height, out to an edge each way; goal colour must
  // lie between the edges on all but one line.
  std::array<int, 8> lefts{}, rights{};
  int n = 0, withoutGoal = 0;
  bool leftAtEdge = false, rightAtEdge = false;
  const int lines = 5;
  for (int k = 0; k < lines; ++k) {
    const int v = (top + (bottom - top) / 4 + (bottom - top) / 2 * k / (lines - 1)) / step * step;
    // Out to an edge, or (blur) to the third pixel in a row without goal colour.
    int l = c.u, r = c.u, off = 0;
    while (l - 2 >= 0 && img.yuvDiff(l, v, l - 2, v) <= p.goalEdgeSide) {
      --l;
      off = isGoal(img.colour(l, v), goal) ? 0 : off + 1;
      if (off >= 3) break;
    }
    l += off;
    off = 0;
    while (r + 2 < W && img.yuvDiff(r, v, r + 2, v) <= p.goalEdgeSide) {
      ++r;
      off = isGoal(img.colour(r, v), goal) ? 0 : off + 1;
      if (off >= 3) break;
    }
    r -= off;
    if (l - 2 < 0) leftAtEdge = true;
    if (r + 2 >= W) rightAtEdge = true;
    bool goalSeen = false;
    for (int u = std::max(0, l - 1); u <= std::min(W - 1, r + 1) && !goalSeen; u += 1) goalSeen = isGoal(img.colour(u, v), goal);
    if (!goalSeen) ++withoutGoal;
    lefts[static_cast<std::size_t>(n)] = l - 1;
    rights[static_cast<std::size_t>(n)] = r + 1;
    ++n;
  }
  if (withoutGoal > 1) return false;
  post.box = {median(lefts, n), top, median(rights, n), bottom};
  post.bottomSeen = !bottomAtImageEdge;
  post.topSeen = !topAtImageEdge;
  post.colour = goal;
  post.distanceFromWidth = false;
  (void)leftAtEdge;
  (void)rightAtEdge;
  return true;
}

// §4.6: the robot's own shoulder, arm or leg in front of a post's lower part ends the scan down
// at its edge, and kinematics on that row would put the post too far (20 rows too high at 2 m is
// about a metre). A bottom within marginPx of the body rows of the post's columns is not taken
// for the base, as one at the image's edge is not.
bool baseMeetsOwnBody(const kinematics::CameraGeometry& g, const ImageBox& b, int marginPx) {
  const int last = std::min(b.right, kinematics::CameraIntrinsics::MAX_WIDTH - 1);
  for (int u = std::max(0, b.left); u <= last; ++u)
    if (b.bottom + marginPx >= static_cast<int>(g.bodyRow[static_cast<std::size_t>(u)])) return true;
  return false;
}

}  // namespace

void detectGoals(const FullRes& img, const Saliency& s, const FieldEdgeResult& edge,
                 const RobotStage1& robots, const kinematics::CameraGeometry& g,
                 const VisionParams& p, VisionFrame& out) {
  out.numPosts = 0;
  const int W = img.im.width;
  for (Colour goal : {Blue, Yellow}) {
    if (out.numPosts >= VisionFrame::MAX_POSTS) break;
    const auto& yh = s.yHist[goal];
    const auto& xh = s.xHist[goal];
    // §4.15.1 the y-histogram maximum, or the 8th row in a row above the threshold if that is
    // higher (a near blue band below a far blue goal).
    int maxRow = -1, maxVal = 0, streak = 0, eighth = -1;
    for (int y = 0; y < s.rows; ++y) {
      const int v = yh[static_cast<std::size_t>(y)];
      if (v > maxVal) maxVal = v, maxRow = y;
      streak = v > p.yHistMin ? streak + 1 : 0;
      if (streak == 8 && eighth < 0) eighth = y;
    }
    if (maxVal <= p.yHistMin) continue;
    const int yCand = eighth >= 0 ? std::min(maxRow, eighth) : maxRow;
    // x-histogram peaks: a peak ends when the value falls to a third of its maximum.
    std::array<Candidate, 8> cands{};
    int nc = 0, peakVal = 0, peakX = -1;
    for (int x = 0; x <= s.cols; ++x) {
      const int v = x < s.cols ? xh[static_cast<std::size_t>(x)] : 0;
      if (v > peakVal) peakVal = v, peakX = x;
      if (peakX >= 0 && v * 3 < peakVal) {
        if (peakVal > p.xHistMin && nc < 8) cands[static_cast<std::size_t>(nc++)] = {peakX * D + D / 2, yCand * D};
        peakVal = 0, peakX = -1;
      }
    }
    const int firstOfColour = out.numPosts;
    for (int i = 0; i < nc && out.numPosts < VisionFrame::MAX_POSTS; ++i) {
      PostDetection post;
      if (!measurePost(img, goal, cands[static_cast<std::size_t>(i)], p, post)) continue;
      const ImageBox& b = post.box;
      if (post.bottomSeen && baseMeetsOwnBody(g, b, p.bodyMarginPx)) post.bottomSeen = false;
      const int w = b.right - b.left + 1, h = b.bottom - b.top + 1;
      // §4.15.3 sanity checks.
      const bool whole = post.topSeen && post.bottomSeen;
      if (w < p.minGoalWidth) continue;
      if (h < (whole ? p.minTotalGoalHeight : p.minGoalHeight)) continue;
      if (static_cast<float>(h) < static_cast<float>(w) * (whole ? p.minGoalRatio : p.minGoalPartialRatio)) continue;
      const int sx = std::clamp((b.left + b.right) / 2 / D, 0, s.cols - 1);
      const int edgeV = edge.edgeRow[static_cast<std::size_t>(sx)] * D;
      if (b.top > edgeV + D) continue;  // top below the field edge
      bool touches = false;
      for (int k = 0; k < out.numPosts; ++k) {
        const ImageBox& o = out.posts[static_cast<std::size_t>(k)].box;
        touches |= b.left <= o.right + 1 && o.left <= b.right + 1;
      }
      if (touches) continue;
      if (post.bottomSeen && b.bottom < edgeV - 2 * D) {
        bool robotBelow = false;
        for (int k = 0; k < robots.num; ++k) {
          const ImageBox& rb = robots.robots[static_cast<std::size_t>(k)].sal;
          robotBelow |= rb.left * D <= b.right && rb.right * D + D - 1 >= b.left && rb.top * D >= b.bottom - 2 * D;
        }
        if (!robotBelow) continue;
        // The robot covers the post's base (§4.15.3): what the scan found is the robot's top, and
        // kinematics on it would put the post metres too far, so the width gives the distance.
        post.bottomSeen = false;
      }
      out.posts[static_cast<std::size_t>(out.numPosts++)] = post;
    }
    // §4.15.4 side: two posts of a colour are left and right; a single one by the crossbar,
    // the side where the x histogram runs on much longer.
    const int numThis = out.numPosts - firstOfColour;
    if (numThis == 2) {
      PostDetection& a = out.posts[static_cast<std::size_t>(firstOfColour)];
      PostDetection& b = out.posts[static_cast<std::size_t>(firstOfColour + 1)];
      const bool aLeft = a.box.left < b.box.left;
      a.side = aLeft ? PostSide::Left : PostSide::Right;
      b.side = aLeft ? PostSide::Right : PostSide::Left;
    } else if (numThis == 1) {
      PostDetection& a = out.posts[static_cast<std::size_t>(firstOfColour)];
      const int mid = std::clamp((a.box.left + a.box.right) / 2 / D, 0, s.cols - 1);
      auto extent = [&](int dir) {
        int x = mid, gaps = 0, len = 0;
        while (x + dir >= 0 && x + dir < s.cols) {
          x += dir;
          if (xh[static_cast<std::size_t>(x)] <= p.histGoalEndThresh) {
            if (++gaps > p.histSkipAllowance) break;
          } else {
            gaps = 0;
          }
          ++len;
        }
        return len - gaps;
      };
      const int l = extent(-1), r = extent(+1);
      a.side = r - l > p.histGoalSepThresh ? PostSide::Left
               : l - r > p.histGoalSepThresh ? PostSide::Right : PostSide::Either;
    }
  }
  // Distance and heading (§4.15.4): kinematics on the base when it is seen, else the width
  // when both sides are inside the image; else the post is not reported.
  int kept = 0;
  for (int i = 0; i < out.numPosts; ++i) {
    PostDetection post = out.posts[static_cast<std::size_t>(i)];
    const ImageBox& b = post.box;
    const float u = 0.5f * static_cast<float>(b.left + b.right);
    const float w = static_cast<float>(b.right - b.left + 1);
    const bool widthInside = b.left > 0 && b.right < W - 1;
    bool ok = false;
    if (post.bottomSeen) {
      const auto rr = g.pixelToRR(u, static_cast<float>(b.bottom));
      if (rr) {
        post.rr = *rr;
        const float sd = 0.1f * rr->distance + 50.0f;
        post.rr.var = {sd * sd, 0, 0, 0.0004f};
        ok = true;
      }
    }
    if (!ok && widthInside) {
      const float camDist = p.goalPostDiameterMm * g.focalPx / w;
      const float vMid = 0.5f * static_cast<float>(b.top + b.bottom);
      const auto ray = g.pixelToRay(u, vMid);
      const float horiz = std::hypot(ray.x, ray.y) / std::sqrt(ray.x * ray.x + ray.y * ray.y + ray.z * ray.z);
      post.rr.distance = camDist * horiz;
      post.distanceFromWidth = true;
      // Blur widens posts (§4.17): a wide variance, growing with distance.
      const float sd = 0.25f * post.rr.distance + 100.0f;
      post.rr.var = {sd * sd, 0, 0, 0.0004f};
      ok = post.rr.distance <= p.maxWidthDistanceMm * 2;
    }
    if (!ok) continue;
    // The heading: from the base if it is well below the horizon; otherwise from a pixel
    // well above it, whose ray's direction does not flip (§4.15.4).
    const float hv = g.horizon.rowAt(u);
    const float vh = static_cast<float>(b.bottom) < hv + p.horizonMarginPx ? std::min(hv - 4 * p.horizonMarginPx, static_cast<float>(b.top)) : static_cast<float>(b.bottom);
    const auto ray = g.pixelToRay(u, vh);
    if (vh != static_cast<float>(b.bottom) || !post.bottomSeen) post.rr.heading = std::atan2(ray.y, ray.x);
    out.posts[static_cast<std::size_t>(kept++)] = post;
  }
  out.numPosts = kept;
}

}  // namespace vision
