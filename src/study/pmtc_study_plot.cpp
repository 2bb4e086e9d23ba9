// PNG figures of the PMTC study (OpenCV drawing): the box plot of |cross-track error| per
// controller (thesis Fig. 7.53(b): box = 25th-75th percentile, band = median, whiskers to the
// data within 1.5 IQR, square = mean, triangle = maximum) and the rudder / propeller time series
// of each controller (Fig. 7.54: the PMTC's sawtooth from discrete, periodic orders).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "ftsim/core/error.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/io/png.hpp"
#include "ftsim/study/pmtc_study.hpp"

namespace ftsim::study {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kBlack(30, 30, 30), kGrid(225, 225, 225), kAxis(90, 90, 90);
const cv::Scalar kColors[4] = {{180, 100, 31}, {14, 127, 255}, {44, 160, 44}, {40, 39, 214}};

double nice_step(double span, int n) {
  if (!(span > 0)) return 1.0;
  const double raw = span / n, mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * mag;
}

void put(cv::Mat& img, const std::string& s, cv::Point p, double scale, int halign = -1) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(s, kFont, scale, 1, &base);
  if (halign == 0) p.x -= sz.width / 2;
  if (halign == 1) p.x -= sz.width;
  cv::putText(img, s, p, kFont, scale, kBlack, 1, cv::LINE_AA);
}

struct Axes {
  cv::Rect r;
  double x0, x1, y0, y1;
  cv::Point map(double x, double y) const {
    return {static_cast<int>(std::lround(r.x + (x - x0) / (x1 - x0) * r.width)),
            static_cast<int>(std::lround(r.y + r.height - (y - y0) / (y1 - y0) * r.height))};
  }
  void frame(cv::Mat& img, const std::string& ylabel, bool xticks,
             const std::string& xlabel) const {
    const double sy = nice_step(y1 - y0, 6), sx = nice_step(x1 - x0, 10);
    char b[32];
    for (double v = std::ceil(y0 / sy) * sy; v <= y1 + 1e-9; v += sy) {
      const cv::Point p = map(x0, v);
      cv::line(img, p, {r.x + r.width, p.y}, kGrid, 1);
      std::snprintf(b, sizeof b, "%g", std::abs(v) < 1e-9 ? 0.0 : v);
      put(img, b, {r.x - 8, p.y + 5}, 0.45, 1);
    }
    if (xticks)
      for (double v = std::ceil(x0 / sx) * sx; v <= x1 + 1e-9; v += sx) {
        const cv::Point p = map(v, y0);
        cv::line(img, p, {p.x, r.y}, kGrid, 1);
        std::snprintf(b, sizeof b, "%g", v);
        put(img, b, {p.x, r.y + r.height + 20}, 0.45, 0);
      }
    cv::rectangle(img, r, kAxis, 1);
    put(img, ylabel, {r.x + 4, r.y - 8}, 0.55);
    if (!xlabel.empty()) put(img, xlabel, {r.x + r.width / 2, r.y + r.height + 42}, 0.5, 0);
  }
};

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

void write_png(const cv::Mat& img, const std::string& path) {
  io::write_file_atomic(path, io::encode_png_bgr(img.data, img.cols, img.rows, img.step));
}

}  // namespace

void plot_study(const std::vector<StudyRun>& all, const std::string& env,
                const std::string& box_png, const std::string& controls_png) {
  std::vector<const StudyRun*> runs;
  for (const auto& r : all)
    if (r.environment == env && !r.xte.empty()) runs.push_back(&r);
  if (runs.empty()) throw InputError("no runs of environment '" + env + "' to plot");
  const int selected = best_pmtc(all, env);
  // Box plot.
  {
    cv::Mat img(720, 240 + 200 * static_cast<int>(runs.size()), CV_8UC3, cv::Scalar(255, 255, 255));
    double hi = 0;
    for (const auto* r : runs) hi = std::max(hi, r->max_xte);
    Axes ax{
        {90, 70, img.cols - 130, 560}, 0, static_cast<double>(runs.size()), 0, 1.08 * hi + 1e-9};
    ax.frame(img, "|cross-track error| of the midship (m)", false, "");
    put(img, env + ": cross-track error (Table 7.9, Fig. 7.53b)", {90, 35}, 0.7);
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const auto& r = *runs[k];
      const double q1 = quantile(r.xte, 0.25), q2 = quantile(r.xte, 0.5),
                   q3 = quantile(r.xte, 0.75);
      const double iqr = q3 - q1;
      double wlo = q3, whi = q1;
      for (double v : r.xte) {
        if (v >= q1 - 1.5 * iqr) wlo = std::min(wlo, v);
        if (v <= q3 + 1.5 * iqr) whi = std::max(whi, v);
      }
      const double xc = static_cast<double>(k) + 0.5;
      const cv::Scalar& c = kColors[k % 4];
      cv::rectangle(img, ax.map(xc - 0.25, q3), ax.map(xc + 0.25, q1), c, 2, cv::LINE_AA);
      cv::line(img, ax.map(xc - 0.25, q2), ax.map(xc + 0.25, q2), c, 3, cv::LINE_AA);
      cv::line(img, ax.map(xc, q3), ax.map(xc, whi), c, 1, cv::LINE_AA);
      cv::line(img, ax.map(xc, q1), ax.map(xc, wlo), c, 1, cv::LINE_AA);
      cv::line(img, ax.map(xc - 0.1, whi), ax.map(xc + 0.1, whi), c, 1, cv::LINE_AA);
      cv::line(img, ax.map(xc - 0.1, wlo), ax.map(xc + 0.1, wlo), c, 1, cv::LINE_AA);
      const cv::Point pm = ax.map(xc, r.mean_xte);
      cv::rectangle(img, {pm.x - 5, pm.y - 5}, {pm.x + 5, pm.y + 5}, kBlack, cv::FILLED);
      const cv::Point px = ax.map(xc, r.max_xte);
      const std::vector<cv::Point> tri = {
          {px.x, px.y - 7}, {px.x - 7, px.y + 5}, {px.x + 7, px.y + 5}};
      cv::fillConvexPoly(img, tri, kBlack, cv::LINE_AA);
      char b[96];
      const cv::Point base = ax.map(xc, 0);
      put(img, r.controller + (static_cast<int>(&r - all.data()) == selected ? " *" : ""),
          {base.x, base.y + 24}, 0.55, 0);
      std::snprintf(b, sizeof b, "mean %.1f  max %.1f m", r.mean_xte, r.max_xte);
      put(img, b, {base.x, base.y + 46}, 0.42, 0);
      std::snprintf(b, sizeof b, "(%.2f B / %.2f B)", r.mean_xte / r.beam, r.max_xte / r.beam);
      put(img, b, {base.x, base.y + 66}, 0.42, 0);
    }
    put(img,
        "box 25-75 %, band median, whiskers 1.5 IQR, square mean, triangle max, * selected PMTC",
        {90, img.rows - 10}, 0.45);
    write_png(img, box_png);
  }
  // Rudder and propeller time series, one pair of panels per run.
  {
    const int ph = 150, gap = 70;
    cv::Mat img(80 + static_cast<int>(runs.size()) * 2 * (ph + gap), 1600, CV_8UC3,
                cv::Scalar(255, 255, 255));
    put(img, env + ": control actions (Fig. 7.54): rudder 1 and propeller 1", {90, 35}, 0.7);
    double t1 = 0;
    for (const auto* r : runs) t1 = std::max(t1, r->t.back());
    int y = 80;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const auto& r = *runs[k];
      for (int panel = 0; panel < 2; ++panel) {
        const auto& v = panel == 0 ? r.rudder : r.rpm;
        double lo = 0, hi = 0;
        for (double a : v)
          if (std::isfinite(a)) lo = std::min(lo, a), hi = std::max(hi, a);
        if (hi - lo < 1) hi = lo + 1;
        Axes ax{{90, y, img.cols - 130, ph}, 0, t1, lo - 0.05 * (hi - lo), hi + 0.05 * (hi - lo)};
        ax.frame(img,
                 r.controller + (panel == 0 ? ": rudder (deg, + starboard)" : ": propeller (rpm)"),
                 true, "time (s)");
        std::vector<cv::Point> pts;
        for (std::size_t i = 0; i < r.t.size(); ++i)
          if (std::isfinite(v[i])) pts.push_back(ax.map(r.t[i], v[i]));
        if (pts.size() > 1) cv::polylines(img, pts, false, kColors[k % 4], 1, cv::LINE_AA);
        y += ph + gap;
      }
    }
    write_png(img, controls_png);
  }
}

}  // namespace ftsim::study
