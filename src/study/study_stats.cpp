#include "study_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "ftsim/core/datetime.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/io/png.hpp"
#include "ftsim/record/safe_output.hpp"

namespace ftsim::study {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt(double v) {
  if (!std::isfinite(v)) return "";
  char b[64];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

/// The quantities of the statistics: name, unit, per-bin reduction (true = minimum).
struct Quantity {
  const char* name;
  const char* unit;
  bool minimum;
};
const Quantity kQuantities[] = {{"ukc", "%", true},
                                {"cross_track", "m", false},
                                {"rudder", "deg", false},
                                {"current_long", "kn", false},
                                {"current_lat", "kn", false}};
constexpr std::size_t kNq = sizeof(kQuantities) / sizeof(kQuantities[0]);
const double kPercentiles[] = {0.05, 0.25, 0.50, 0.75, 0.95};

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// --------------------------------------------------------------------------- plotting
struct Band {
  std::vector<double> x;
  std::vector<std::array<double, 7>> y;  // p5 p25 p50 p75 p95 min max
};

/// Percentile bands against x: min-max and 5-95 % shaded, 25-75 % darker, the median a line;
/// optional horizontal rule (e.g. the UKC limit).
void write_png(const cv::Mat& img, const std::string& path) {
  io::write_file_atomic(path, io::encode_png_bgr(img.data, img.cols, img.rows, img.step));
}

cv::Mat render_bands(const Band& b, const std::string& title, const std::string& xlabel,
                     const std::string& ylabel, std::optional<double> rule, bool x_is_time,
                     bool legend);

void plot_bands(const Band& b, const std::string& title, const std::string& xlabel,
                const std::string& ylabel, std::optional<double> rule, const std::string& path,
                bool x_is_time, bool legend = true) {
  write_png(render_bands(b, title, xlabel, ylabel, rule, x_is_time, legend), path);
}

cv::Mat render_bands(const Band& b, const std::string& title, const std::string& xlabel,
                     const std::string& ylabel, std::optional<double> rule, bool x_is_time,
                     bool legend) {
  const int W = 1400, H = 700, L = 110, R = 30, T = 60, B = 80;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  double x0 = kInf, x1 = -kInf, y0 = kInf, y1 = -kInf;
  for (std::size_t i = 0; i < b.x.size(); ++i) {
    x0 = std::min(x0, b.x[i]);
    x1 = std::max(x1, b.x[i]);
    for (double v : b.y[i])
      if (std::isfinite(v)) {
        y0 = std::min(y0, v);
        y1 = std::max(y1, v);
      }
  }
  if (rule) {
    y0 = std::min(y0, *rule);
    y1 = std::max(y1, *rule);
  }
  if (!(x1 > x0)) x1 = x0 + 1;
  if (!(y1 > y0)) y1 = y0 + 1;
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad;
  y1 += pad;
  auto px = [&](double x) { return L + static_cast<int>((x - x0) / (x1 - x0) * (W - L - R)); };
  auto py = [&](double y) { return T + static_cast<int>((y1 - y) / (y1 - y0) * (H - T - B)); };
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  // grid and ticks
  for (int k = 0; k <= 5; ++k) {
    const double yv = y0 + (y1 - y0) * k / 5.0, xv = x0 + (x1 - x0) * k / 5.0;
    cv::line(img, {L, py(yv)}, {W - R, py(yv)}, cv::Scalar(225, 225, 225), 1);
    cv::line(img, {px(xv), T}, {px(xv), H - B}, cv::Scalar(225, 225, 225), 1);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g", yv);
    cv::putText(img, buf, {10, py(yv) + 5}, font, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    std::string xl;
    if (x_is_time) {
      xl = format_utc(xv).substr(5, 11);  // MM-DDThh:mm
    } else {
      std::snprintf(buf, sizeof buf, "%.4g", xv / 1000.0);
      xl = buf;
    }
    cv::putText(img, xl, {px(xv) - 30, H - B + 25}, font, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  cv::rectangle(img, {L, T}, {W - R, H - B}, cv::Scalar(0, 0, 0), 1);
  auto poly_band = [&](int lo, int hi, const cv::Scalar& colour) {
    // one quadrilateral per segment between consecutive finite points
    for (std::size_t i = 0; i + 1 < b.x.size(); ++i) {
      const auto& a = b.y[i];
      const auto& c = b.y[i + 1];
      if (!std::isfinite(a[static_cast<std::size_t>(lo)]) ||
          !std::isfinite(c[static_cast<std::size_t>(lo)]))
        continue;
      std::vector<cv::Point> q = {{px(b.x[i]), py(a[static_cast<std::size_t>(lo)])},
                                  {px(b.x[i + 1]), py(c[static_cast<std::size_t>(lo)])},
                                  {px(b.x[i + 1]), py(c[static_cast<std::size_t>(hi)])},
                                  {px(b.x[i]), py(a[static_cast<std::size_t>(hi)])}};
      cv::fillConvexPoly(img, q, colour, cv::LINE_AA);
    }
  };
  poly_band(5, 6, cv::Scalar(245, 225, 215));  // min-max
  poly_band(0, 4, cv::Scalar(235, 195, 170));  // 5-95 %
  poly_band(1, 3, cv::Scalar(215, 150, 110));  // 25-75 %
  for (std::size_t i = 0; i + 1 < b.x.size(); ++i)
    if (std::isfinite(b.y[i][2]) && std::isfinite(b.y[i + 1][2]))
      cv::line(img, {px(b.x[i]), py(b.y[i][2])}, {px(b.x[i + 1]), py(b.y[i + 1][2])},
               cv::Scalar(140, 60, 10), 2, cv::LINE_AA);
  if (b.x.size() == 1 && std::isfinite(b.y[0][2]))
    cv::circle(img, {px(b.x[0]), py(b.y[0][2])}, 4, cv::Scalar(140, 60, 10), -1);
  if (rule)
    cv::line(img, {L, py(*rule)}, {W - R, py(*rule)}, cv::Scalar(0, 0, 220), 2, cv::LINE_AA);
  cv::putText(img, title, {L, 35}, font, 0.75, cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
  cv::putText(img, xlabel, {W / 2 - 100, H - 25}, font, 0.6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, ylabel, {10, T - 10}, font, 0.6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  if (legend)
    cv::putText(img, "median; 25-75 %, 5-95 %, min-max bands" + std::string(rule ? "; rule" : ""),
                {W - 520, 35}, font, 0.5, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  else if (rule)
    cv::putText(img, "red: the rule; strip: green admissible, red not, grey failed", {W - 560, 35},
                font, 0.5, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  return img;
}

/// Admissible departures as a strip: green = allowed, red = not, grey = failed case.
void plot_windows(const std::vector<double>& dep, const std::vector<int>& state,
                  const std::vector<double>& min_ukc, double rule, const std::string& path) {
  Band b;
  for (std::size_t i = 0; i < dep.size(); ++i) {
    b.x.push_back(dep[i]);
    const double v = min_ukc[i];
    b.y.push_back({v, v, v, v, v, v, v});
  }
  // Reuse the band plot for the min UKC line, then mark the states along the bottom.
  cv::Mat img = render_bands(b, "Min gross UKC per departure, windows (rule " + fmt(rule) + " %)",
                             "departure (UTC)", "min UKC [% of draft]", rule, true, false);
  const int W = img.cols, H = img.rows, L = 110, R = 30;
  double x0 = kInf, x1 = -kInf;
  for (double d : dep) {
    x0 = std::min(x0, d);
    x1 = std::max(x1, d);
  }
  if (!(x1 > x0)) x1 = x0 + 1;
  for (std::size_t i = 0; i < dep.size(); ++i) {
    const int x = L + static_cast<int>((dep[i] - x0) / (x1 - x0) * (W - L - R));
    const cv::Scalar c =
        state[i] == 1 ? cv::Scalar(60, 170, 60)
                      : (state[i] == 0 ? cv::Scalar(40, 40, 210) : cv::Scalar(150, 150, 150));
    cv::rectangle(img, {x - 4, H - 55}, {x + 4, H - 45}, c, -1);
  }
  write_png(img, path);
}

}  // namespace

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

json case_record(const RunOutput& out, const Case& c, double bin) {
  const Trajectory& tr = out.result.trajectory;
  auto has = [&](const std::string& n) {
    for (const auto& col : tr.columns)
      if (col.name == n) return true;
    return false;
  };
  const auto t = tr.series("time"), x = tr.series("x"), y = tr.series("y");
  const auto hd = tr.series("heading");
  const auto u_mid = tr.series("ukc_gross"), u_bow = tr.series("ukc_gross_bow"),
             u_st = tr.series("ukc_gross_stern");
  const auto cn = tr.series("current_north"), ce = tr.series("current_east");
  std::vector<double> xte = has("cross_track") ? tr.series("cross_track") : std::vector<double>();
  std::vector<double> along = has("along_track") ? tr.series("along_track") : std::vector<double>();
  std::vector<std::vector<double>> rudders;
  for (const auto& col : tr.columns)
    if (col.name.rfind("rudder", 0) == 0 && col.unit == "deg")
      rudders.push_back(tr.series(col.name));
  std::size_t n = t.size();
  // A run stopped by leaving the mesh ends on a row whose bow or stern is outside (bed "at the
  // datum" there): that row is not waterway data, leave it out of the statistics.
  if (out.result.end_reason == "outside domain" && n > 1) --n;
  // Running distance: the along-track distance of a track pilot, else the distance sailed.
  std::vector<double> s(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!along.empty() && std::isfinite(along[i]))
      s[i] = along[i];
    else if (i > 0)
      s[i] = s[i - 1] + std::hypot(x[i] - x[i - 1], y[i] - y[i - 1]);
  }
  std::array<std::vector<double>, kNq> q;  // per sample
  for (std::size_t i = 0; i < n; ++i) {
    const double u = std::min({u_mid[i], u_bow[i], u_st[i]});
    const double psi = hd[i] * std::numbers::pi / 180.0;
    const double cl = cn[i] * std::cos(psi) + ce[i] * std::sin(psi);
    const double ct = -cn[i] * std::sin(psi) + ce[i] * std::cos(psi);
    double rud = 0;
    for (const auto& r : rudders) rud = std::max(rud, std::abs(r[i]));
    q[0].push_back(u);
    q[1].push_back(xte.empty() ? std::nan("") : std::abs(xte[i]));
    q[2].push_back(rudders.empty() ? std::nan("") : rud);
    q[3].push_back(std::abs(cl) / 0.514444);
    q[4].push_back(std::abs(ct) / 0.514444);
  }
  json r;
  r["id"] = c.id;
  r["status"] = "ok";
  json params = json::array();
  for (const auto& [k, v] : c.params) params.push_back({k, v});
  r["params"] = params;
  r["departure"] = c.scenario.start_time ? json(format_utc(*c.scenario.start_time)) : json(nullptr);
  r["departure_s"] = c.scenario.start_time ? json(*c.scenario.start_time) : json(nullptr);
  r["end_reason"] = out.result.end_reason;
  r["sailed_time_s"] = out.result.sailed_time;
  r["draft_m"] = out.ship->particulars.draft;
  // Minimum gross UKC (7.2) over bow, midship and stern: where and when.
  std::size_t imin = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (q[0][i] < q[0][imin]) imin = i;
  if (n > 0 && std::isfinite(q[0][imin])) {
    r["min_ukc_pct"] = q[0][imin];
    const char* where = u_bow[imin] <= std::min(u_mid[imin], u_st[imin])
                            ? "bow"
                            : (u_st[imin] <= u_mid[imin] ? "stern" : "midship");
    r["min_ukc_where"] = where;
    r["min_ukc_t_s"] = t[imin];
    r["min_ukc_time"] =
        c.scenario.start_time ? json(format_utc(*c.scenario.start_time + t[imin])) : json(nullptr);
    r["min_ukc_x_m"] = x[imin];
    r["min_ukc_y_m"] = y[imin];
    r["min_ukc_distance_m"] = s[imin];
  } else {
    r["min_ukc_pct"] = nullptr;
  }
  double mx = 0, mean = 0, mr = 0;
  std::size_t cnt = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isfinite(q[1][i])) {
      mx = std::max(mx, q[1][i]);
      mean += q[1][i];
      ++cnt;
    }
    if (std::isfinite(q[2][i])) mr = std::max(mr, q[2][i]);
  }
  r["max_abs_xte_m"] = xte.empty() ? json(nullptr) : json(mx);
  r["mean_abs_xte_m"] = cnt ? json(mean / static_cast<double>(cnt)) : json(nullptr);
  r["max_abs_rudder_deg"] = rudders.empty() ? json(nullptr) : json(mr);
  r["distance_m"] = n ? s.back() : 0.0;
  json ev = json::array();
  for (const auto& e : out.result.events) ev.push_back(e.kind);
  r["events"] = ev;
  r["kpis"] = out.kpis;
  // Per quantity: the distribution over the case's samples, and the per-bin reduction.
  json dist, bins;
  int nb = 0;
  for (std::size_t i = 0; i < n; ++i)
    nb = std::max(nb, static_cast<int>(std::floor(std::max(0.0, s[i]) / bin)) + 1);
  for (std::size_t k = 0; k < kNq; ++k) {
    std::vector<double> v;
    for (double a : q[k])
      if (std::isfinite(a)) v.push_back(a);
    json d = json::array();
    if (!v.empty()) {
      for (double p : kPercentiles) d.push_back(percentile(v, p));
      d.push_back(*std::min_element(v.begin(), v.end()));
      d.push_back(*std::max_element(v.begin(), v.end()));
    }
    dist[kQuantities[k].name] = d;
    std::vector<double> red(static_cast<std::size_t>(nb), kQuantities[k].minimum ? kInf : -kInf);
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(q[k][i])) continue;
      const auto b = static_cast<std::size_t>(std::floor(std::max(0.0, s[i]) / bin));
      red[b] = kQuantities[k].minimum ? std::min(red[b], q[k][i]) : std::max(red[b], q[k][i]);
    }
    json bj = json::array();
    for (double a : red) bj.push_back(num(a));
    bins[kQuantities[k].name] = bj;
  }
  r["distribution"] = dist;
  r["bins"] = bins;
  return r;
}

json write_statistics(const std::string& dir, const json& plan, const std::vector<json>& records,
                      std::optional<double> rule) {
  const fs::path sd = fs::path(dir) / "stats";
  output::create_folders(sd.string());
  const double bin = plan["bin_m"].get<double>();
  // ---- cases.csv
  std::vector<std::string> pnames;
  if (!records.empty())
    for (const auto& p : records.front()["params"]) pnames.push_back(p[0]);
  std::string csv = "id,status";
  for (const auto& p : pnames) csv += "," + p;
  csv +=
      ",min_ukc [%],min_ukc_where,min_ukc_time,min_ukc_t [s],min_ukc_x [m],min_ukc_y [m],"
      "min_ukc_distance [m],max_abs_xte [m],mean_abs_xte [m],max_abs_rudder [deg],events,"
      "end_reason,sailed_time [s],error\n";
  auto g = [](const json& j, const char* k) -> std::string {
    if (!j.contains(k) || j[k].is_null()) return "";
    if (j[k].is_number()) return fmt(j[k].get<double>());
    return j[k].get<std::string>();
  };
  auto clean = [](std::string v) {
    for (char& ch : v)
      if (ch == ',' || ch == '\n' || ch == '"') ch = ';';
    return v;
  };
  for (const auto& r : records) {
    csv += r["id"].get<std::string>() + "," + r["status"].get<std::string>();
    for (const auto& p : r["params"]) csv += "," + clean(p[1].get<std::string>());
    std::string evs;
    if (r.contains("events"))
      for (const auto& e : r["events"]) evs += (evs.empty() ? "" : " ") + e.get<std::string>();
    csv += "," + g(r, "min_ukc_pct") + "," + g(r, "min_ukc_where") + "," + g(r, "min_ukc_time") +
           "," + g(r, "min_ukc_t_s") + "," + g(r, "min_ukc_x_m") + "," + g(r, "min_ukc_y_m") + "," +
           g(r, "min_ukc_distance_m") + "," + g(r, "max_abs_xte_m") + "," + g(r, "mean_abs_xte_m") +
           "," + g(r, "max_abs_rudder_deg") + "," + clean(evs) + "," + clean(g(r, "end_reason")) +
           "," + g(r, "sailed_time_s") + "," + clean(g(r, "error")) + "\n";
  }
  io::write_file_atomic((fs::path(dir) / "cases.csv").string(), csv);

  // ---- study.json
  json st;
  st["study"] = plan["study"];
  st["cases"] = records.size();
  json failed = json::array();
  const json* best = nullptr;
  for (const auto& r : records) {
    if (r["status"] != "ok") {
      failed.push_back({{"id", r["id"]}, {"error", r["error"]}});
      continue;
    }
    if (r["min_ukc_pct"].is_number() &&
        (!best || r["min_ukc_pct"].get<double>() < (*best)["min_ukc_pct"].get<double>()))
      best = &r;
  }
  st["ok"] = records.size() - failed.size();
  st["failed"] = failed;
  if (best) {
    const json& b = *best;
    st["min_ukc_pct"] = {{"value", b["min_ukc_pct"]},   {"case", b["id"]},
                         {"departure", b["departure"]}, {"time", b["min_ukc_time"]},
                         {"t_s", b["min_ukc_t_s"]},     {"x_m", b["min_ukc_x_m"]},
                         {"y_m", b["min_ukc_y_m"]},     {"distance_m", b["min_ukc_distance_m"]},
                         {"where", b["min_ukc_where"]}};
  } else {
    st["min_ukc_pct"] = nullptr;
  }
  // ---- windows: maximal runs of consecutive admissible departures (in departure order).
  std::vector<const json*> by_dep;
  for (const auto& r : records) by_dep.push_back(&r);
  auto dep_of = [](const json* r, std::size_t i) {
    return (*r).contains("departure_s") && (*r)["departure_s"].is_number()
               ? (*r)["departure_s"].get<double>()
               : static_cast<double>(i);
  };
  std::vector<std::pair<double, const json*>> order;
  for (std::size_t i = 0; i < by_dep.size(); ++i)
    order.emplace_back(dep_of(by_dep[i], i), by_dep[i]);
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  st["ukc_rule_pct"] = rule ? json(*rule) : json(nullptr);
  json windows = json::array();
  std::string wcsv = "departure,id,min_ukc [%],admissible\n";
  std::vector<double> wdep, wmin;
  std::vector<int> wstate;
  if (rule) {
    std::optional<std::size_t> open;
    auto close = [&](std::size_t last) {
      windows.push_back({{"from", (*order[*open].second)["departure"]},
                         {"to", (*order[last].second)["departure"]},
                         {"cases", last - *open + 1}});
      open.reset();
    };
    for (std::size_t i = 0; i < order.size(); ++i) {
      const json& r = *order[i].second;
      const bool okc = r["status"] == "ok" && r["min_ukc_pct"].is_number();
      // Admissible: the transit ran without touching bottom or bank or leaving the mesh, and its
      // minimum gross UKC (7.2) met the rule.
      bool touched = false;
      for (const auto& e : r["events"])
        touched = touched || e == "grounding" || e == "bank_contact" || e == "outside_domain";
      const bool adm = okc && !touched && r["min_ukc_pct"].get<double>() >= *rule;
      if (adm && !open) open = i;
      if (!adm && open) close(i - 1);
      wcsv += g(r, "departure") + "," + r["id"].get<std::string>() + "," +
              (okc ? fmt(r["min_ukc_pct"].get<double>()) : "") + "," +
              (okc ? (adm ? "yes" : "no") : "failed") + "\n";
      wdep.push_back(order[i].first);
      wmin.push_back(okc ? r["min_ukc_pct"].get<double>() : std::nan(""));
      wstate.push_back(okc ? (adm ? 1 : 0) : -1);
    }
    if (open) close(order.size() - 1);
    io::write_file_atomic((sd / "windows.csv").string(), wcsv);
    plot_windows(wdep, wstate, wmin, *rule, (sd / "windows.png").string());
  }
  st["windows"] = windows;

  // ---- percentiles along the running distance (binned) and over departure time.
  std::size_t nbins = 0;
  for (const auto& r : records)
    if (r["status"] == "ok") nbins = std::max(nbins, r["bins"]["ukc"].size());
  for (std::size_t k = 0; k < kNq; ++k) {
    const Quantity& qn = kQuantities[k];
    std::string a = "distance_from [m],distance_to [m],cases,p5 [" + std::string(qn.unit) +
                    "],p25,p50,p75,p95,min,max\n";
    Band band;
    for (std::size_t b = 0; b < nbins; ++b) {
      std::vector<double> v;
      for (const auto& r : records)
        if (r["status"] == "ok" && b < r["bins"][qn.name].size() &&
            r["bins"][qn.name][b].is_number())
          v.push_back(r["bins"][qn.name][b].get<double>());
      a += fmt(static_cast<double>(b) * bin) + "," + fmt(static_cast<double>(b + 1) * bin) + "," +
           std::to_string(v.size());
      std::array<double, 7> row;
      row.fill(std::nan(""));
      if (!v.empty()) {
        for (std::size_t p = 0; p < 5; ++p) row[p] = percentile(v, kPercentiles[p]);
        row[5] = *std::min_element(v.begin(), v.end());
        row[6] = *std::max_element(v.begin(), v.end());
      }
      for (double x : row) a += "," + fmt(x);
      a += "\n";
      if (!v.empty()) {
        band.x.push_back((static_cast<double>(b) + 0.5) * bin);
        band.y.push_back(row);
      }
    }
    io::write_file_atomic((sd / (std::string("along_route_") + qn.name + ".csv")).string(), a);
    const std::string ylab =
        std::string(qn.name) + " [" + qn.unit + "]" +
        (qn.minimum ? " (per-bin minimum of each case)" : " (per-bin maximum)");
    if (!band.x.empty())
      plot_bands(band, std::string(plan["study"]) + ": " + qn.name + " along the route",
                 "running distance [km]", ylab,
                 (k == 0 && rule) ? std::optional<double>(*rule) : std::nullopt,
                 (sd / (std::string("along_route_") + qn.name + ".png")).string(), false);
    // over departure: each case's distribution over its samples
    std::string d = "departure,id,p5 [" + std::string(qn.unit) + "],p25,p50,p75,p95,min,max\n";
    Band db;
    for (std::size_t i = 0; i < order.size(); ++i) {
      const json& r = *order[i].second;
      if (r["status"] != "ok") continue;
      const json& dist = r["distribution"][qn.name];
      d += g(r, "departure") + "," + r["id"].get<std::string>();
      std::array<double, 7> row;
      row.fill(std::nan(""));
      for (std::size_t p = 0; p < dist.size() && p < 7; ++p) row[p] = dist[p].get<double>();
      for (double x : row) d += "," + fmt(x);
      d += "\n";
      if (!dist.empty()) {
        db.x.push_back(order[i].first);
        db.y.push_back(row);
      }
    }
    io::write_file_atomic((sd / (std::string("over_departure_") + qn.name + ".csv")).string(), d);
    if (!db.x.empty())
      plot_bands(db, std::string(plan["study"]) + ": " + qn.name + " over departure time",
                 "departure (UTC)", std::string(qn.name) + " [" + qn.unit + "]",
                 (k == 0 && rule) ? std::optional<double>(*rule) : std::nullopt,
                 (sd / (std::string("over_departure_") + qn.name + ".png")).string(), true);
  }
  io::write_file_atomic((fs::path(dir) / "study.json").string(), st.dump(2) + "\n");
  return st;
}

}  // namespace ftsim::study
