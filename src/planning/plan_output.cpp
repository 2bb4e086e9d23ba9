#include "ftsim/planning/plan_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "ftsim/core/error.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/io/png.hpp"

namespace ftsim::planning {

namespace {
std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.4f", v);
  return b;
}
std::string comment_safe(std::string s) {
  for (std::size_t p; (p = s.find("--")) != std::string::npos;) s.replace(p, 2, "- -");
  return s;
}
}  // namespace

std::string track_xml(const PlanResult& r, const std::string& name, const std::string& comment) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- " << comment_safe(comment) << " -->\n"
    << "<track name=\"" << name << "\">\n  <table name=\"waypoints\">\n"
    << "    <col name=\"x\" type=\"real\" unit=\"m\"/>\n"
    << "    <col name=\"y\" type=\"real\" unit=\"m\"/>\n"
    << "    <col name=\"radius\" type=\"real\" unit=\"m\"/>\n";
  for (const Waypoint& w : r.waypoints)
    o << "    <row>" << num(w.x) << "; " << num(w.y) << "; " << num(w.radius) << "</row>\n";
  o << "  </table>\n</track>\n";
  return o.str();
}

std::string track_csv(const PlanResult& r, const std::string& comment) {
  std::ostringstream o;
  o << "# " << comment << "\nx [m],y [m],radius [m]\n";
  for (const Waypoint& w : r.waypoints)
    o << num(w.x) << "," << num(w.y) << "," << num(w.radius) << "\n";
  return o.str();
}

namespace {

/// A field as a colour image (viridis), x up; non-finite values black.
cv::Mat field_image(const GridMap& m, const std::vector<double>& f) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : f)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  cv::Mat g(static_cast<int>(m.rows), static_cast<int>(m.cols), CV_8U);
  cv::Mat mask(g.size(), CV_8U, cv::Scalar(0));
  for (std::size_t i = 0; i < m.rows; ++i)
    for (std::size_t j = 0; j < m.cols; ++j) {
      const double v = f[m.index(i, j)];
      const int r = static_cast<int>(m.rows - 1 - i), c = static_cast<int>(j);
      const bool ok = std::isfinite(v) && m.free[m.index(i, j)];
      g.at<std::uint8_t>(r, c) =
          ok && hi > lo ? static_cast<std::uint8_t>(std::lround(255.0 * (v - lo) / (hi - lo))) : 0;
      mask.at<std::uint8_t>(r, c) = ok ? 255 : 0;
    }
  cv::Mat col;
  cv::applyColorMap(g, col, cv::COLORMAP_VIRIDIS);
  cv::Mat out(g.size(), CV_8UC3, cv::Scalar(40, 40, 40));
  col.copyTo(out, mask);
  return out;
}

cv::Mat map_image(const GridMap& m) {
  cv::Mat out(static_cast<int>(m.rows), static_cast<int>(m.cols), CV_8UC3);
  for (std::size_t i = 0; i < m.rows; ++i)
    for (std::size_t j = 0; j < m.cols; ++j)
      out.at<cv::Vec3b>(static_cast<int>(m.rows - 1 - i), static_cast<int>(j)) =
          m.free[m.index(i, j)] ? cv::Vec3b(235, 225, 200) : cv::Vec3b(30, 30, 30);
  return out;
}

}  // namespace

void write_plan_png(const GridMap& m, const PlanResult& r, const Point& start, const Point& goal,
                    const std::string& path) {
  // Scale so that the longer side is ~ 700 px and the shorter at least ~ 150 px (integer
  // up-scaling of small maps), the longer at most 1400 px.
  const double longest = static_cast<double>(std::max(m.rows, m.cols));
  const double shortest = static_cast<double>(std::min(m.rows, m.cols));
  double s = std::min(std::max(700.0 / longest, 150.0 / shortest), 1400.0 / longest);
  if (s > 1) s = std::floor(s);
  const cv::Size sz(std::max(1, static_cast<int>(std::lround(static_cast<double>(m.cols) * s))),
                    std::max(1, static_cast<int>(std::lround(static_cast<double>(m.rows) * s))));
  auto px = [&](const Point& p) {
    return cv::Point2d((m.v(p.y) + 0.5) * s, (static_cast<double>(m.rows) - 0.5 - m.u(p.x)) * s);
  };
  auto draw_path = [&](cv::Mat& img, bool waypoints) {
    std::vector<cv::Point> dense;
    for (const Point& p : r.path) dense.emplace_back(px(p));
    cv::polylines(img, dense, false, cv::Scalar(0, 0, 255), std::max(1, static_cast<int>(s / 3)),
                  cv::LINE_AA);
    if (waypoints) {
      std::vector<cv::Point> w;
      for (const auto& p : r.waypoints) w.emplace_back(px({p.x, p.y}));
      cv::polylines(img, w, false, cv::Scalar(255, 120, 0), 1, cv::LINE_AA);
      for (const auto& q : w)
        cv::circle(img, q, std::max(3, static_cast<int>(s)), cv::Scalar(255, 120, 0), 2);
    }
    cv::circle(img, px(start), std::max(4, static_cast<int>(1.5 * s)), cv::Scalar(0, 200, 0), -1);
    cv::drawMarker(img, px(goal), cv::Scalar(0, 0, 255), cv::MARKER_TILTED_CROSS,
                   std::max(10, static_cast<int>(4 * s)), 2);
  };
  std::vector<std::pair<std::string, cv::Mat>> panels;
  cv::Mat a;
  cv::resize(map_image(m), a, sz, 0, 0, cv::INTER_NEAREST);
  panels.push_back({"map", a});
  cv::Mat b;
  cv::resize(field_image(m, r.speed), b, sz, 0, 0, cv::INTER_NEAREST);
  panels.push_back({"speed map", b});
  cv::Mat c;
  cv::resize(field_image(m, r.arrival), c, sz, 0, 0, cv::INTER_NEAREST);
  draw_path(c, false);
  panels.push_back({"arrival time", c});
  cv::Mat d = a.clone();
  draw_path(d, true);
  panels.push_back({"path (" + method_name(r.method) + ")", d});

  const bool tall = m.rows > 2 * m.cols;  // 1 x 4 for tall maps, 2 x 2 otherwise
  const int ncol = tall ? 4 : 2, nrow = tall ? 1 : 2, title = 28, gap = 8;
  cv::Mat page(nrow * (sz.height + title + gap) + gap, ncol * (sz.width + gap) + gap, CV_8UC3,
               cv::Scalar(255, 255, 255));
  for (int k = 0; k < 4; ++k) {
    const int x = gap + (k % ncol) * (sz.width + gap);
    const int y = gap + (k / ncol) * (sz.height + title + gap);
    cv::putText(page, panels[static_cast<std::size_t>(k)].first, {x, y + 18},
                cv::FONT_HERSHEY_SIMPLEX, tall ? 0.45 : 0.6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    panels[static_cast<std::size_t>(k)].second.copyTo(
        page(cv::Rect(x, y + title, sz.width, sz.height)));
  }
  // Written under a temporary name and renamed: never half a picture (PNG through libpng).
  io::write_file_atomic(path, io::encode_png_bgr(page.data, page.cols, page.rows, page.step[0]));
}

}  // namespace ftsim::planning
