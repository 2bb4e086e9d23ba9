#include "ftsim/plot/run_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "ftsim/core/error.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/io/png.hpp"

namespace ftsim::plot {

namespace {

constexpr int kShift = 4;  // sub-pixel bits for anti-aliased lines
constexpr double kSub = 1 << kShift;
const cv::Scalar kBlack(30, 30, 30), kGrid(225, 225, 225), kAxis(90, 90, 90);
const cv::Scalar kBlue(180, 100, 31), kRed(40, 39, 214), kGreen(44, 160, 44), kOrange(14, 127, 255),
    kPurple(189, 103, 148), kGrey(150, 150, 150);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

/// Tick step of 1, 2 or 5 x 10^k giving at most about `n` intervals over `span`.
double nice_step(double span, int n) {
  if (!(span > 0)) return 1.0;
  const double raw = span / n, mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * mag;
}

std::string tick_label(double v, double step) {
  char buf[32];
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < 1e-12 * step ? 0.0 : v);
  return buf;
}

void text(cv::Mat& img, const std::string& s, cv::Point p, double scale, const cv::Scalar& c,
          int thick = 1, int halign = 0 /* -1 left, 0 centre, 1 right */, bool vcentre = false) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(s, kFont, scale, thick, &base);
  if (halign == 0) p.x -= sz.width / 2;
  if (halign == 1) p.x -= sz.width;
  if (vcentre) p.y += sz.height / 2;
  cv::putText(img, s, p, kFont, scale, c, thick, cv::LINE_AA);
}

/// A rectangular plot area with data ranges and a data -> pixel mapping.
struct Panel {
  cv::Rect r;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  cv::Point map(double x, double y) const {
    const double px = r.x + (x - x0) / (x1 - x0) * r.width;
    const double py = r.y + r.height - (y - y0) / (y1 - y0) * r.height;
    return {static_cast<int>(std::lround(px * kSub)), static_cast<int>(std::lround(py * kSub))};
  }

  void frame(cv::Mat& img, const std::string& xlabel, const std::string& ylabel, int nx, int ny,
             bool xticks = true) const {
    const double sx = nice_step(x1 - x0, nx), sy = nice_step(y1 - y0, ny);
    for (double v = std::ceil(x0 / sx) * sx; v <= x1 + 1e-9 * sx; v += sx) {
      const int px = r.x + static_cast<int>(std::lround((v - x0) / (x1 - x0) * r.width));
      cv::line(img, {px, r.y}, {px, r.y + r.height}, kGrid, 1);
      cv::line(img, {px, r.y + r.height}, {px, r.y + r.height + 5}, kAxis, 1);
      if (xticks) text(img, tick_label(v, sx), {px, r.y + r.height + 20}, 0.45, kBlack);
    }
    for (double v = std::ceil(y0 / sy) * sy; v <= y1 + 1e-9 * sy; v += sy) {
      const int py =
          r.y + r.height - static_cast<int>(std::lround((v - y0) / (y1 - y0) * r.height));
      cv::line(img, {r.x, py}, {r.x + r.width, py}, kGrid, 1);
      cv::line(img, {r.x - 5, py}, {r.x, py}, kAxis, 1);
      text(img, tick_label(v, sy), {r.x - 8, py}, 0.45, kBlack, 1, 1, true);
    }
    if (y0 < 0 && y1 > 0) {  // zero line
      const int py = r.y + r.height - static_cast<int>(std::lround(-y0 / (y1 - y0) * r.height));
      cv::line(img, {r.x, py}, {r.x + r.width, py}, kGrey, 1);
    }
    cv::rectangle(img, r, kAxis, 1);
    if (!xlabel.empty()) text(img, xlabel, {r.x + r.width / 2, r.y + r.height + 42}, 0.5, kBlack);
    if (!ylabel.empty()) text(img, ylabel, {r.x + 6, r.y - 8}, 0.55, kBlack, 1, -1);
  }

  void series(cv::Mat& img, const std::vector<double>& xs, const std::vector<double>& ys,
              const cv::Scalar& c, int thick = 2, bool dashed = false) const {
    std::vector<cv::Point> pts;
    auto flush = [&] {
      if (pts.size() >= 2) {
        if (!dashed) {
          cv::polylines(img, pts, false, c, thick, cv::LINE_AA, kShift);
        } else {
          for (std::size_t i = 1; i < pts.size(); ++i)
            if ((i / 4) % 2 == 0) cv::line(img, pts[i - 1], pts[i], c, thick, cv::LINE_AA, kShift);
        }
      }
      pts.clear();
    };
    for (std::size_t i = 0; i < xs.size() && i < ys.size(); ++i) {
      if (!std::isfinite(xs[i]) || !std::isfinite(ys[i])) {
        flush();
        continue;
      }
      pts.push_back(map(xs[i], ys[i]));
    }
    flush();
  }

  void hline(cv::Mat& img, double y, const cv::Scalar& c) const {
    if (y < y0 || y > y1) return;
    const cv::Point a = map(x0, y), b = map(x1, y);
    for (int k = 0; k < 60; k += 2) {
      const cv::Point p(a.x + (b.x - a.x) * k / 60, a.y), q(a.x + (b.x - a.x) * (k + 1) / 60, a.y);
      cv::line(img, p, q, c, 1, cv::LINE_AA, kShift);
    }
  }
};

void range_of(const std::vector<double>& v, double& lo, double& hi) {
  for (double a : v)
    if (std::isfinite(a)) lo = std::min(lo, a), hi = std::max(hi, a);
}

/// Pad a data range (and give a flat series a visible band).
void pad(double& lo, double& hi, double min_span) {
  if (!(hi >= lo)) lo = 0, hi = 1;
  double span = hi - lo;
  if (span < min_span) {
    const double c = 0.5 * (lo + hi);
    lo = c - 0.5 * min_span;
    hi = c + 0.5 * min_span;
    span = min_span;
  }
  lo -= 0.06 * span;
  hi += 0.06 * span;
}

bool has(const Trajectory& t, const std::string& name) {
  for (const auto& c : t.columns)
    if (c.name == name) return true;
  return false;
}

struct Legend {
  std::vector<std::pair<std::string, cv::Scalar>> items;
  void draw(cv::Mat& img, const cv::Rect& r) const {
    int x = r.x + r.width - 10;
    for (auto it = items.rbegin(); it != items.rend(); ++it) {
      int base = 0;
      const cv::Size sz = cv::getTextSize(it->first, kFont, 0.45, 1, &base);
      x -= sz.width;
      text(img, it->first, {x, r.y - 8}, 0.45, kBlack, 1, -1);
      cv::line(img, {x - 26, r.y - 12}, {x - 6, r.y - 12}, it->second, 2, cv::LINE_AA);
      x -= 40;
    }
  }
};

void draw_ship(cv::Mat& img, const Panel& p, double x, double y, double psi, double L, double B,
               const cv::Scalar& c) {
  // Body outline (x forward, y starboard): pointed bow, parallel body, square stern.
  const double bx[] = {0.5 * L, 0.30 * L, -0.45 * L, -0.5 * L, -0.5 * L, -0.45 * L, 0.30 * L};
  const double by[] = {0.0, 0.5 * B, 0.5 * B, 0.4 * B, -0.4 * B, -0.5 * B, -0.5 * B};
  std::vector<cv::Point> pts;
  const double cs = std::cos(psi), sn = std::sin(psi);
  for (int i = 0; i < 7; ++i) {
    const double n = x + bx[i] * cs - by[i] * sn, e = y + bx[i] * sn + by[i] * cs;
    pts.push_back(p.map(e, n));  // horizontal = east, vertical = north
  }
  cv::polylines(img, pts, true, c, 1, cv::LINE_AA, kShift);
}

}  // namespace

PlotInfo info_from_summary(const std::string& path) {
  std::ifstream in(path);
  if (!in) return {};
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception&) {
    return {};  // not a summary: plot without it
  }
  return info_from_summary(j);
}

PlotInfo info_from_summary(const nlohmann::json& j) {
  PlotInfo info;
  if (!j.is_object()) return info;
  char buf[256];
  const auto num = [&](const char* k) -> std::optional<double> {
    if (j.contains(k) && j[k].is_number()) return j[k].get<double>();
    return std::nullopt;
  };
  std::string ship =
      j.contains("ship") && j["ship"].contains("name") ? j["ship"]["name"].get<std::string>() : "";
  if (j.contains("ship") && j["ship"].contains("lpp_m"))
    info.lpp = j["ship"]["lpp_m"].get<double>();
  if (j.contains("ship") && j["ship"].contains("beam_m"))
    info.beam = j["ship"]["beam_m"].get<double>();
  if (j.contains("ship") && j["ship"].contains("folder") && j["ship"]["folder"].is_string()) {
    const std::string folder =
        std::filesystem::path(j["ship"]["folder"].get<std::string>()).filename().string();
    if (!folder.empty()) ship = folder + ": " + ship;  // names may repeat across ship folders
  }
  std::string man = j.value("manoeuvre", "");
  if (man == "ZIGZAG" && num("heading_change_deg"))
    info.heading_lines = {*num("heading_change_deg"), -*num("heading_change_deg")};
  if (man == "ZIGZAG" && num("rudder_angle_deg") && num("heading_change_deg")) {
    std::snprintf(buf, sizeof buf, "zigzag %.0f/%.0f (%s first)", *num("rudder_angle_deg"),
                  *num("heading_change_deg"), j.value("first_side", "").c_str());
    man = buf;
  } else if (man == "TURNINGCIRCLE" && num("rudder_angle_deg")) {
    std::snprintf(buf, sizeof buf, "turning circle, rudder %.0f deg %s", *num("rudder_angle_deg"),
                  j.value("side", "").c_str());
    man = buf;
  }
  if ((man == "ACCELERATION" || man == "STOP") && num("target_rpm")) {
    std::snprintf(buf, sizeof buf, "%s to %.1f rpm", man == "STOP" ? "stop" : "acceleration",
                  *num("target_rpm"));
    man = buf;
  } else if (man == "RUDDERSTEP" && num("rudder_angle_deg")) {
    std::snprintf(buf, sizeof buf, "rudder step %.0f deg %s", *num("rudder_angle_deg"),
                  j.value("side", "").c_str());
    man = buf;
  }
  std::string depth = "deep water";
  if (num("depth_m")) {
    std::snprintf(buf, sizeof buf, "h = %.1f m (h/T = %.2f)", *num("depth_m"),
                  num("h_over_t").value_or(0));
    depth = buf;
  }
  std::snprintf(buf, sizeof buf, "%s  -  %s  -  %.1f kn, %.1f rpm, %s", ship.c_str(), man.c_str(),
                num("speed_kn").value_or(0), num("rpm").value_or(0), depth.c_str());
  info.title = buf;
  std::string sub;
  const auto add = [&](const char* key, const char* label, const char* f) {
    if (auto v = num(key)) {
      std::snprintf(buf, sizeof buf, f, *v);
      sub += (sub.empty() ? "" : "    ") + std::string(label) + " " + buf;
    }
  };
  add("first_overshoot_deg", "1st overshoot", "%.1f deg");
  add("second_overshoot_deg", "2nd overshoot", "%.1f deg");
  add("third_overshoot_deg", "3rd overshoot", "%.1f deg");
  add("period_s", "period", "%.0f s");
  add("advance_m", "advance", "%.0f m");
  add("transfer_m", "transfer", "%.0f m");
  add("tactical_diameter_m", "tactical diameter", "%.0f m");
  add("steady_turning_diameter_m", "steady diameter", "%.0f m");
  add("steady_speed_kn", "steady speed", "%.2f kn");
  add("time_to_95pct_s", "95 % of speed change in", "%.0f s");
  add("stopping_time_s", "stopping time", "%.0f s");
  add("head_reach_m", "head reach", "%.0f m");
  add("nomoto_k_1s", "Nomoto K", "%.4f 1/s");
  add("nomoto_t_s", "T", "%.0f s");
  add("track_reach_m", "track reach", "%.0f m");
  add("sailed_time_s", "sailed", "%.0f s");
  info.subtitle =
      sub + (j.contains("end_reason") ? "    (" + j["end_reason"].get<std::string>() + ")" : "");
  return info;
}

void plot_run(const Trajectory& tr, const PlotInfo& info, const std::string& png_path) {
  for (const char* c : {"time", "x", "y", "heading"})
    if (!has(tr, c))
      throw InputError({png_path, 0, ""},
                       std::string("trajectory has no '") + c + "' column to plot");
  if (tr.rows.size() < 2)
    throw InputError({png_path, 0, ""}, "trajectory has fewer than 2 rows: nothing to plot");
  const auto t = tr.series("time"), x = tr.series("x"), y = tr.series("y");
  auto psi = tr.series("heading");
  for (double& a : psi) a = units::deg(a);

  cv::Mat img(info.height, info.width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int top = 80;
  text(img, info.title.empty() ? "ftsim run" : info.title, {info.width / 2, 32}, 0.8, kBlack, 2);
  if (!info.subtitle.empty()) text(img, info.subtitle, {info.width / 2, 60}, 0.5, kBlack);

  // ---- track panel: east horizontal, north vertical, equal scale
  const int side = std::min(info.height - top - 80, info.width / 2 - 60);
  Panel trk;
  trk.r = cv::Rect(90, top + 25, side, side);
  double e0 = 1e300, e1 = -1e300, n0 = 1e300, n1 = -1e300;
  range_of(y, e0, e1);
  range_of(x, n0, n1);
  const double margin = info.lpp.value_or(0.0) * 0.6;
  e0 -= margin, e1 += margin, n0 -= margin, n1 += margin;
  const double span = std::max({e1 - e0, n1 - n0, 1.0}) * 1.08;
  const double ec = 0.5 * (e0 + e1), nc = 0.5 * (n0 + n1);
  trk.x0 = ec - span / 2, trk.x1 = ec + span / 2, trk.y0 = nc - span / 2, trk.y1 = nc + span / 2;
  trk.frame(img, "east y [m]", "north x [m]  (track of midship)", 8, 8);
  for (const auto& line : info.waterway) {  // waterway under the track
    std::vector<double> we, wn;
    for (const auto& [xn, ye] : line) {
      wn.push_back(xn);
      we.push_back(ye);
    }
    trk.series(img, we, wn, cv::Scalar(60, 110, 160), 1);
  }
  trk.series(img, y, x, kBlue, 2);
  if (info.lpp && info.beam) {
    const double dur = t.back() - t.front();
    const double every = nice_step(dur, 14);
    for (double ts = t.front(); ts <= t.back() + 1e-9; ts += every) {
      const auto it = std::lower_bound(t.begin(), t.end(), ts - 1e-9);
      const std::size_t i = static_cast<std::size_t>(it - t.begin());
      if (i < t.size()) draw_ship(img, trk, x[i], y[i], psi[i], *info.lpp, *info.beam, kBlack);
    }
    draw_ship(img, trk, x.back(), y.back(), psi.back(), *info.lpp, *info.beam, kBlack);
    text(img, "ship outline every " + tick_label(every, every) + " s",
         {trk.r.x + 8, trk.r.y + trk.r.height - 10}, 0.45, kGrey, 1, -1);
  }

  {
    const cv::Point p0 = trk.map(y.front(), x.front());
    cv::circle(img, p0, 5 * static_cast<int>(kSub), kGreen, -1, cv::LINE_AA, kShift);
    text(img, "start", {p0.x / static_cast<int>(kSub) + 10, p0.y / static_cast<int>(kSub) + 5}, 0.5,
         kGreen, 1, -1);
  }

  // ---- time histories
  struct Hist {
    std::string label;
    std::vector<std::pair<std::vector<double>, std::pair<std::string, cv::Scalar>>> lines;
    std::vector<double> hlines;
    double min_span;
  };
  std::vector<Hist> hs;
  {
    Hist h{"", {}, {}, 2.0};
    if (has(tr, "heading_change")) {
      h.label = "heading change [deg]";
      h.lines.push_back({tr.series("heading_change"), {"heading change", kBlue}});
      h.hlines = info.heading_lines;
    } else {
      std::vector<double> u = psi;
      for (std::size_t i = 1; i < u.size(); ++i)
        u[i] = u[i - 1] + units::wrap_pi(psi[i] - psi[i - 1]);
      for (double& a : u) a = units::to_deg(a);
      h.label = "heading [deg]";
      h.lines.push_back({u, {"heading", kBlue}});
    }
    hs.push_back(h);
  }
  if (has(tr, "rudder1")) {
    Hist h{"rudder angle [deg]  (+ = starboard helm)", {}, {}, 2.0};
    h.lines.push_back({tr.series("rudder1"), {"rudder 1", kRed}});
    if (has(tr, "rudder2")) h.lines.push_back({tr.series("rudder2"), {"rudder 2", kOrange}});
    if (has(tr, "rudder_order")) h.lines.push_back({tr.series("rudder_order"), {"order", kGrey}});
    hs.push_back(h);
  }
  if (has(tr, "speed")) {
    Hist h{"speed [kn]", {}, {}, 0.5};
    h.lines.push_back({tr.series("speed"), {"over ground", kGreen}});
    hs.push_back(h);
  }
  if (has(tr, "r")) {
    Hist h{"yaw rate r [deg/s]", {}, {}, 0.05};
    h.lines.push_back({tr.series("r"), {"r", kPurple}});
    if (has(tr, "drift")) {
      Hist d{"drift angle [deg]", {}, {}, 1.0};
      d.lines.push_back({tr.series("drift"), {"drift", kOrange}});
      hs.push_back(h);
      hs.push_back(d);
    } else {
      hs.push_back(h);
    }
  }
  if (has(tr, "n1")) {
    Hist h{"propeller rate [rpm]", {}, {}, 1.0};
    h.lines.push_back({tr.series("n1"), {"n1", kBlack}});
    if (has(tr, "n2")) h.lines.push_back({tr.series("n2"), {"n2", kOrange}});
    hs.push_back(h);
  }

  const int hx = trk.r.x + trk.r.width + 110, hw = info.width - hx - 30;
  const int gap = 30, bottom = info.height - 50;
  const int ph =
      (bottom - (top + 25) - gap * (static_cast<int>(hs.size()) - 1)) / static_cast<int>(hs.size());
  for (std::size_t k = 0; k < hs.size(); ++k) {
    Panel p;
    p.r = cv::Rect(hx, top + 25 + static_cast<int>(k) * (ph + gap), hw, ph);
    p.x0 = t.front(), p.x1 = t.back();
    double lo = 1e300, hi = -1e300;
    for (const auto& l : hs[k].lines) range_of(l.first, lo, hi);
    pad(lo, hi, hs[k].min_span);
    p.y0 = lo, p.y1 = hi;
    const bool last = k + 1 == hs.size();
    p.frame(img, last ? "time [s]" : "", hs[k].label, 10, 4, last);
    for (double hl : hs[k].hlines) p.hline(img, hl, kGrey);
    Legend lg;
    for (std::size_t i = 0; i < hs[k].lines.size(); ++i) {
      const auto& l = hs[k].lines[i];
      const bool order = l.second.first == "order";
      p.series(img, t, l.first, l.second.second, order ? 1 : 2, order);
      if (hs[k].lines.size() > 1) lg.items.push_back(l.second);
    }
    lg.draw(img, p.r);
  }

  CV_Assert(img.type() == CV_8UC3);
  io::write_file_atomic(png_path, io::encode_png_bgr(img.data, img.cols, img.rows, img.step[0]));
}

void plot_comparison(const Trajectory& tr, const PlotInfo& info, const std::string& png_path) {
  for (const char* c : {"time", "x_measured", "y_measured", "x_simulated", "y_simulated",
                        "heading_measured", "heading_simulated", "r_measured", "r_simulated"})
    if (!has(tr, c))
      throw InputError({png_path, 0, ""},
                       std::string("comparison has no '") + c + "' column to plot");
  if (tr.rows.size() < 2)
    throw InputError({png_path, 0, ""}, "comparison has fewer than 2 rows: nothing to plot");
  const auto t = tr.series("time");
  const auto xm = tr.series("x_measured"), ym = tr.series("y_measured");
  const auto xs = tr.series("x_simulated"), ys = tr.series("y_simulated");

  cv::Mat img(info.height, info.width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int top = 80;
  text(img, info.title.empty() ? "ftsim replay" : info.title, {info.width / 2, 32}, 0.8, kBlack, 2);
  if (!info.subtitle.empty()) text(img, info.subtitle, {info.width / 2, 60}, 0.5, kBlack);

  const int side = std::min(info.height - top - 80, info.width / 2 - 60);
  Panel trk;
  trk.r = cv::Rect(90, top + 25, side, side);
  double e0 = 1e300, e1 = -1e300, n0 = 1e300, n1 = -1e300;
  range_of(ym, e0, e1);
  range_of(ys, e0, e1);
  range_of(xm, n0, n1);
  range_of(xs, n0, n1);
  const double margin = info.lpp.value_or(0.0) * 0.6;
  e0 -= margin, e1 += margin, n0 -= margin, n1 += margin;
  const double span = std::max({e1 - e0, n1 - n0, 1e-3}) * 1.08;
  const double ec = 0.5 * (e0 + e1), nc = 0.5 * (n0 + n1);
  trk.x0 = ec - span / 2, trk.x1 = ec + span / 2, trk.y0 = nc - span / 2, trk.y1 = nc + span / 2;
  trk.frame(img, "east y [m]", "north x [m]  (track of midship)", 8, 8);
  trk.series(img, ym, xm, kBlack, 2);
  trk.series(img, ys, xs, kRed, 2);
  Legend tl;
  tl.items = {{"measured", kBlack}, {"simulated", kRed}};
  tl.draw(img, trk.r);

  struct Hist {
    std::string label, measured, simulated;
    double min_span;
  };
  std::vector<Hist> hs = {{"heading [deg]", "heading_measured", "heading_simulated", 5.0},
                          {"yaw rate [deg/s]", "r_measured", "r_simulated", 0.5}};
  if (has(tr, "rudder_measured")) hs.push_back({"rudder [deg]", "rudder_measured", "", 5.0});
  if (has(tr, "rps_measured")) hs.push_back({"propeller [rps]", "rps_measured", "", 1.0});
  const int hx = trk.r.x + trk.r.width + 110, hw = info.width - hx - 30;
  const int gap = 30, bottom = info.height - 50;
  const int ph =
      (bottom - (top + 25) - gap * (static_cast<int>(hs.size()) - 1)) / static_cast<int>(hs.size());
  for (std::size_t k = 0; k < hs.size(); ++k) {
    Panel p;
    p.r = cv::Rect(hx, top + 25 + static_cast<int>(k) * (ph + gap), hw, ph);
    p.x0 = t.front(), p.x1 = t.back();
    const auto m = tr.series(hs[k].measured);
    const auto sim = hs[k].simulated.empty() ? std::vector<double>() : tr.series(hs[k].simulated);
    double lo = 1e300, hi = -1e300;
    range_of(m, lo, hi);
    range_of(sim, lo, hi);
    pad(lo, hi, hs[k].min_span);
    p.y0 = lo, p.y1 = hi;
    const bool last = k + 1 == hs.size();
    p.frame(img, last ? "time [s]" : "", hs[k].label, 10, 4, last);
    p.series(img, t, m, kBlack, 2);
    if (!sim.empty()) {
      p.series(img, t, sim, kRed, 2);
      Legend lg;
      lg.items = {{"measured", kBlack}, {"simulated", kRed}};
      lg.draw(img, p.r);
    }
  }
  CV_Assert(img.type() == CV_8UC3);
  io::write_file_atomic(png_path, io::encode_png_bgr(img.data, img.cols, img.rows, img.step[0]));
}

}  // namespace ftsim::plot
