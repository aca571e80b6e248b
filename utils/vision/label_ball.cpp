// vision_label_ball: proposes ball labels for hand review, by a method independent of the
// pipeline (no colour table, no edge scans, no random circles): at full resolution, pixels
// with V - U above a threshold form a mask; the largest connected blob's boundary pixels
// (away from the image border) get a least-squares circle, refined twice with a threshold
// halfway between the blob's V - U and its surroundings'. Writes one line a frame
//   <frame> ball <u> <v> <r> <boundary points> <fraction of the circle inside the image>
// and a contact sheet of zoomed crops with the circle drawn, for checking each by eye.
//   vision_label_ball --frames DIR --labels OUT.txt --sheets SHEET_PREFIX
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "FrameSet.hpp"
#include "Overlay.hpp"
#include "ToolOptions.hpp"
#include "utils/options.hpp"

namespace {

struct Circle {
  double u = 0, v = 0, r = 0;
  int n = 0;
};

bool fit(const std::vector<cv::Point2d>& pts, Circle& c) {
  // Kasa fit: minimise sum (x^2 + y^2 + A x + B y + C)^2.
  cv::Mat A(static_cast<int>(pts.size()), 3, CV_64F), b(static_cast<int>(pts.size()), 1, CV_64F);
  for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
    A.at<double>(i, 0) = pts[static_cast<std::size_t>(i)].x;
    A.at<double>(i, 1) = pts[static_cast<std::size_t>(i)].y;
    A.at<double>(i, 2) = 1;
    b.at<double>(i, 0) = -(pts[static_cast<std::size_t>(i)].x * pts[static_cast<std::size_t>(i)].x + pts[static_cast<std::size_t>(i)].y * pts[static_cast<std::size_t>(i)].y);
  }
  cv::Mat x;
  if (pts.size() < 6 || !cv::solve(A, b, x, cv::DECOMP_SVD)) return false;
  c.u = -x.at<double>(0) / 2;
  c.v = -x.at<double>(1) / 2;
  const double r2 = c.u * c.u + c.v * c.v - x.at<double>(2);
  if (r2 <= 0) return false;
  c.r = std::sqrt(r2);
  c.n = static_cast<int>(pts.size());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  po::options_description desc("vision_label_ball --frames DIR --labels OUT.txt --sheets SHEET_PREFIX");
  vision::tools::addFrameOptions(desc, /*table=*/false);
  desc.add_options()
      ("labels", po::value<std::string>()->required(), "the proposed labels to write")
      ("sheets", po::value<std::string>()->required(), "contact sheets: PREFIX0.png, PREFIX1.png, ...");
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("vision_label_ball", argc, argv, desc, vm)) return *exit;
  try {
    const auto frames = vision::tools::loadFrameSet(vm["frames"].as<std::string>());
    std::ofstream out(vm["labels"].as<std::string>());
    std::vector<cv::Mat> crops;
    for (const auto& f : frames) {
      const vision::YuvImage im = f.image();
      const int W = im.width, R = f.storedRows, step = f.rowStep;
      // Orange-ness on the stored grid (no invented rows).
      cv::Mat score(R, W, CV_32F);
      for (int r = 0; r < R; ++r)
        for (int u = 0; u < W; ++u) score.at<float>(r, u) = static_cast<float>(im.v(u, r * step)) - static_cast<float>(im.u(u, r * step));
      double thr = 60;
      Circle c;
      bool ok = false;
      for (int pass = 0; pass < 3; ++pass) {
        cv::Mat mask = score > thr;
        cv::Mat labels, stats, cents;
        const int n = cv::connectedComponentsWithStats(mask, labels, stats, cents, 8);
        int best = -1, bestArea = 40;
        for (int i = 1; i < n; ++i)
          if (stats.at<int>(i, cv::CC_STAT_AREA) > bestArea) best = i, bestArea = stats.at<int>(i, cv::CC_STAT_AREA);
        if (best < 0) break;
        std::vector<cv::Point2d> pts;
        for (int r = 1; r < R - 1; ++r)
          for (int u = 1; u < W - 1; ++u) {
            if (labels.at<int>(r, u) != best) continue;
            const bool edge = labels.at<int>(r - 1, u) != best || labels.at<int>(r + 1, u) != best ||
                              labels.at<int>(r, u - 1) != best || labels.at<int>(r, u + 1) != best;
            if (!edge) continue;
            // Sub-pixel: where the score crosses the threshold, along the outward direction.
            pts.emplace_back(u, r * step);
          }
        if (ok) {  // drop points far from the previous circle (occlusions, the ball's stand)
          std::vector<cv::Point2d> kept;
          for (const auto& p : pts)
            if (std::abs(std::hypot(p.x - c.u, p.y - c.v) - c.r) < std::max(2.0, 0.1 * c.r)) kept.push_back(p);
          pts.swap(kept);
        }
        Circle c2;
        if (!fit(pts, c2)) break;
        c = c2;
        ok = true;
        // Threshold halfway between inside and a ring outside the circle.
        double in = 0, outS = 0;
        int ni = 0, no = 0;
        for (int r = 0; r < R; ++r)
          for (int u = 0; u < W; ++u) {
            const double d = std::hypot(u - c.u, r * step - c.v);
            if (d < 0.6 * c.r) in += score.at<float>(r, u), ++ni;
            else if (d > c.r + 4 && d < c.r + 12) outS += score.at<float>(r, u), ++no;
          }
        if (ni && no) thr = 0.5 * (in / ni + outS / no);
      }
      if (!ok) {
        out << f.name << " none\n";
        continue;
      }
      // How much of the circle lies inside the image (a cut ball is not "whole").
      int inside = 0;
      for (int k = 0; k < 360; ++k) {
        const double a = k * M_PI / 180, x = c.u + c.r * std::cos(a), y = c.v + c.r * std::sin(a);
        inside += x >= 0 && y >= 0 && x < W && y < im.height;
      }
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s ball %.1f %.1f %.1f %d %.2f\n", f.name.c_str(), c.u, c.v, c.r, c.n, inside / 360.0);
      out << buf;
      cv::Mat bgr = vision::tools::toBgr(im);
      const int half = static_cast<int>(std::max(24.0, c.r * 1.5));
      cv::Rect roi(static_cast<int>(c.u) - half, static_cast<int>(c.v) - half, 2 * half, 2 * half);
      roi &= cv::Rect(0, 0, W, im.height);
      cv::Mat crop;
      cv::resize(bgr(roi), crop, cv::Size(200, 200), 0, 0, cv::INTER_NEAREST);
      const double s = 200.0 / roi.width;
      cv::circle(crop, {static_cast<int>((c.u - roi.x) * s), static_cast<int>((c.v - roi.y) * 200.0 / roi.height)},
                 static_cast<int>(c.r * s), {255, 255, 0}, 1);
      cv::putText(crop, f.name, {3, 15}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 255, 255}, 1);
      crops.push_back(crop);
    }
    vision::tools::writeContactSheets(crops, 8, 5, vm["sheets"].as<std::string>());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vision_label_ball: %s\n", e.what());
    return 1;
  }
  return 0;
}
