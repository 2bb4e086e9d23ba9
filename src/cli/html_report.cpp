#include "html_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "ftsim/core/datetime.hpp"
#include "ftsim/io/xml_writer.hpp"

namespace ftsim::cli {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Text for HTML and SVG (the same escapes as XML).
std::string esc(const std::string& s) { return io::xml_escape(s); }

std::string num(double v, int prec = 4) {
  if (!std::isfinite(v)) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.*g", prec, v);
  return b;
}

std::string fx(double v) {  // SVG coordinate
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b",
                          "#e377c2", "#7f7f7f", "#bcbd22", "#17becf", "#d62728"};

/// Ticks at 1, 2, 5 x 10^k covering [lo, hi].
std::vector<double> ticks(double lo, double hi, int want = 6) {
  std::vector<double> t;
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / want, p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = p;
  for (double f : {1.0, 2.0, 5.0, 10.0})
    if (f * p >= raw) {
      step = f * p;
      break;
    }
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step)
    t.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return t;
}

/// An x-y chart in SVG with axes, ticks and labels; `equal` keeps one scale on both axes.
class Chart {
 public:
  Chart(std::string id, std::string xlabel, std::string ylabel, double w = 760, double h = 280)
      : id_(std::move(id)), xl_(std::move(xlabel)), yl_(std::move(ylabel)), w_(w), h_(h) {}
  void extend(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0_ = std::min(x0_, x);
    x1_ = std::max(x1_, x);
    y0_ = std::min(y0_, y);
    y1_ = std::max(y1_, y);
  }
  void extend(const std::vector<double>& x, const std::vector<double>& y) {
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) extend(x[i], y[i]);
  }
  bool empty() const { return !(x1_ >= x0_); }
  void finish_range(bool equal) {
    if (empty()) x0_ = y0_ = 0, x1_ = y1_ = 1;
    if (x1_ == x0_) x0_ -= 1, x1_ += 1;
    if (y1_ == y0_) y0_ -= 1, y1_ += 1;
    const double px = (x1_ - x0_) * 0.03, py = (y1_ - y0_) * 0.05;
    x0_ -= px, x1_ += px, y0_ -= py, y1_ += py;
    if (equal) {
      const double sx = (x1_ - x0_) / pw(), sy = (y1_ - y0_) / ph(), s = std::max(sx, sy);
      const double cx = (x0_ + x1_) / 2, cy = (y0_ + y1_) / 2;
      x0_ = cx - s * pw() / 2, x1_ = cx + s * pw() / 2;
      y0_ = cy - s * ph() / 2, y1_ = cy + s * ph() / 2;
    }
  }
  double X(double x) const { return ml_ + (x - x0_) / (x1_ - x0_) * pw(); }
  double Y(double y) const { return mt_ + (y1_ - y) / (y1_ - y0_) * ph(); }
  /// A polyline (split at non-finite values).
  void line(const std::vector<double>& x, const std::vector<double>& y, const std::string& colour,
            const std::string& cls, double width = 1.5, const std::string& extra = "") {
    std::string pts;
    auto flush = [&] {
      if (!pts.empty())
        body_ += "<polyline class=\"" + cls + "\" fill=\"none\" stroke=\"" + colour +
                 "\" stroke-width=\"" + num(width) + "\" " + extra + " points=\"" + pts + "\"/>\n";
      pts.clear();
    };
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
      if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
        flush();
        continue;
      }
      pts += fx(X(x[i])) + "," + fx(Y(y[i])) + " ";
    }
    flush();
  }
  /// A band between two curves over x.
  void band(const std::vector<double>& x, const std::vector<double>& lo,
            const std::vector<double>& hi, const std::string& colour, double opacity,
            const std::string& cls) {
    std::string pts;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (std::isfinite(hi[i])) pts += fx(X(x[i])) + "," + fx(Y(hi[i])) + " ";
    for (std::size_t i = x.size(); i-- > 0;)
      if (std::isfinite(lo[i])) pts += fx(X(x[i])) + "," + fx(Y(lo[i])) + " ";
    body_ += "<polygon class=\"" + cls + "\" fill=\"" + colour + "\" fill-opacity=\"" +
             num(opacity) + "\" stroke=\"none\" points=\"" + pts + "\"/>\n";
  }
  void dot(double x, double y, double r, const std::string& colour, const std::string& cls,
           const std::string& title) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    body_ += "<circle class=\"" + cls + "\" cx=\"" + fx(X(x)) + "\" cy=\"" + fx(Y(y)) + "\" r=\"" +
             num(r) + "\" fill=\"" + colour + "\"><title>" + esc(title) + "</title></circle>\n";
  }
  void rect(double xa, double ya, double xb, double yb, const std::string& colour,
            const std::string& cls, const std::string& title) {
    const double l = X(std::min(xa, xb)), r = X(std::max(xa, xb));
    const double t = Y(std::max(ya, yb)), b = Y(std::min(ya, yb));
    body_ += "<rect class=\"" + cls + "\" x=\"" + fx(l) + "\" y=\"" + fx(t) + "\" width=\"" +
             fx(std::max(r - l, 1.0)) + "\" height=\"" + fx(std::max(b - t, 1.0)) + "\" fill=\"" +
             colour + "\"><title>" + esc(title) + "</title></rect>\n";
  }
  void hline(double y, const std::string& colour, const std::string& cls,
             const std::string& label) {
    body_ += "<line class=\"" + cls + "\" x1=\"" + fx(ml_) + "\" x2=\"" + fx(ml_ + pw()) +
             "\" y1=\"" + fx(Y(y)) + "\" y2=\"" + fx(Y(y)) + "\" stroke=\"" + colour +
             "\" stroke-dasharray=\"6 3\"/>\n<text x=\"" + fx(ml_ + pw() - 4) + "\" y=\"" +
             fx(Y(y) - 4) + "\" text-anchor=\"end\" fill=\"" + colour + "\">" + esc(label) +
             "</text>\n";
  }
  /// x tick labels from a function (e.g. times).
  std::string svg(const std::string& title,
                  const std::function<std::string(double)>& xfmt = nullptr) const {
    std::string s = "<svg id=\"" + id_ +
                    "\" class=\"chart\" xmlns=\"http://www.w3.org/2000/svg\" " + "width=\"" +
                    fx(w_) + "\" height=\"" + fx(h_) + "\" viewBox=\"0 0 " + fx(w_) + " " + fx(h_) +
                    "\" role=\"img\"><title>" + esc(title) + "</title>\n";
    s += "<rect x=\"" + fx(ml_) + "\" y=\"" + fx(mt_) + "\" width=\"" + fx(pw()) + "\" height=\"" +
         fx(ph()) + "\" fill=\"#fbfbfb\" stroke=\"#999\"/>\n";
    for (double t : ticks(x0_, x1_))
      s += "<line x1=\"" + fx(X(t)) + "\" x2=\"" + fx(X(t)) + "\" y1=\"" + fx(mt_) + "\" y2=\"" +
           fx(mt_ + ph()) + "\" stroke=\"#e4e4e4\"/><text class=\"tick\" x=\"" + fx(X(t)) +
           "\" y=\"" + fx(mt_ + ph() + 14) + "\" text-anchor=\"middle\">" +
           esc(xfmt ? xfmt(t) : num(t)) + "</text>\n";
    for (double t : ticks(y0_, y1_, 5))
      s += "<line x1=\"" + fx(ml_) + "\" x2=\"" + fx(ml_ + pw()) + "\" y1=\"" + fx(Y(t)) +
           "\" y2=\"" + fx(Y(t)) + "\" stroke=\"#e4e4e4\"/><text class=\"tick\" x=\"" +
           fx(ml_ - 4) + "\" y=\"" + fx(Y(t) + 4) + "\" text-anchor=\"end\">" + num(t) +
           "</text>\n";
    s += body_;
    s += "<text x=\"" + fx(ml_ + pw() / 2) + "\" y=\"" + fx(h_ - 6) + "\" text-anchor=\"middle\">" +
         esc(xl_) + "</text>\n";
    s += "<text transform=\"translate(14," + fx(mt_ + ph() / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">" + esc(yl_) + "</text>\n</svg>\n";
    return s;
  }

 private:
  double pw() const { return w_ - ml_ - mr_; }
  double ph() const { return h_ - mt_ - mb_; }
  std::string id_, xl_, yl_, body_;
  double w_, h_, ml_ = 62, mr_ = 14, mt_ = 12, mb_ = 40;
  double x0_ = std::numeric_limits<double>::infinity(), x1_ = -x0_, y0_ = x0_, y1_ = -x0_;
};

std::vector<double> scaled(const std::vector<double>& v, double k) {
  std::vector<double> o(v);
  for (double& x : o) x *= k;
  return o;
}

std::string track_svg(const OutputsModel& m) {
  Chart c("track-map", "east [km] (local frame)", "north [km]", 760, 520);
  const double k = 1e-3;
  c.extend(scaled(m.plan_east, k), scaled(m.plan_north, k));
  for (const auto& r : m.runs) c.extend(scaled(r.east, k), scaled(r.north, k));
  c.finish_range(true);
  c.line(scaled(m.plan_east, k), scaled(m.plan_north, k), "#444", "planned-track", 1.2,
         "stroke-dasharray=\"5 3\"");
  for (std::size_t i = 0; i < m.runs.size(); ++i)
    c.line(scaled(m.runs[i].east, k), scaled(m.runs[i].north, k), kColours[i % 10], "case-track",
           1.4);
  for (const auto& r : m.runs)
    for (const auto& e : r.events)
      c.dot(e.east * k, e.north * k, e.kind == "min_ukc" ? 3.5 : 5,
            e.kind == "min_ukc" ? "#0050a0" : "#d00000", "event event-" + e.kind,
            r.id + " " + e.kind + " t=" + num(e.t) + " s" +
                (std::isfinite(e.value) ? " UKC " + num(e.value) + " m" : "") + " " + e.detail);
  return c.svg("Tracks on the waterway");
}

const RouteStat* stat(const OutputsModel& m, const std::string& q) {
  for (const auto& s : m.along_route)
    if (s.quantity == q) return &s;
  return nullptr;
}

std::string along_svg(const OutputsModel& m, const std::string& q, const std::string& id,
                      const std::string& ylabel, double rule) {
  Chart c(id, "running distance [km]", ylabel);
  const RouteStat* s = stat(m, q);
  std::vector<double> mid;
  if (s) {
    for (std::size_t i = 0; i < s->from.size(); ++i) mid.push_back((s->from[i] + s->to[i]) / 2e3);
    c.extend(mid, s->min);
    c.extend(mid, s->max);
  } else {
    for (const auto& r : m.runs) c.extend(scaled(r.along, 1e-3), q == "ukc" ? r.ukc_pct : r.xte);
  }
  if (std::isfinite(rule)) c.extend(mid.empty() ? 0.0 : mid[0], rule);
  c.finish_range(false);
  if (s) {
    c.band(mid, s->min, s->max, "#1f77b4", 0.12, "band band-minmax");
    c.band(mid, s->p5, s->p95, "#1f77b4", 0.22, "band band-p5-p95");
    c.band(mid, s->p25, s->p75, "#1f77b4", 0.35, "band band-p25-p75");
    c.line(mid, s->p50, "#0b3d6b", "median", 1.8);
  } else {
    for (std::size_t i = 0; i < m.runs.size(); ++i)
      c.line(scaled(m.runs[i].along, 1e-3), q == "ukc" ? m.runs[i].ukc_pct : m.runs[i].xte,
             kColours[i % 10], "case-curve", 1.4);
  }
  if (std::isfinite(rule)) c.hline(rule, "#d00000", "rule", "rule " + num(rule) + " %");
  return c.svg(ylabel + " along the route");
}

std::string windows_svg(const OutputsModel& m, std::size_t& departures) {
  Chart c("windows-timeline", "departure (UTC)", "", 760, 150);
  departures = 0;
  if (m.windows.rows.empty()) return "";
  const std::size_t dc = m.windows.col("departure"), ac = m.windows.col("admissible");
  std::vector<double> t;
  for (const auto& r : m.windows.rows) t.push_back(parse_utc(r[dc]));
  const double step =
      t.size() > 1 ? (t.back() - t.front()) / static_cast<double>(t.size() - 1) : 600.0;
  c.extend(t.front() - step / 2, 0);
  c.extend(t.back() + step / 2, 2);
  c.finish_range(false);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const bool ok = m.windows.rows[i][ac] == "yes";
    c.rect(t[i] - step * 0.45, 0.1, t[i] + step * 0.45, 0.9, ok ? "#2ca02c" : "#d62728",
           ok ? "departure admissible" : "departure inadmissible",
           m.windows.rows[i][dc] + " " + m.windows.rows[i][m.windows.col("id")] + " min UKC " +
               m.windows.rows[i][m.windows.col("min_ukc [%]")] + " %");
    ++departures;
  }
  if (m.study_json.contains("windows"))
    for (const auto& w : m.study_json["windows"])
      if (w["from"].is_string() && w["to"].is_string())
        c.rect(parse_utc(w["from"].get<std::string>()) - step * 0.45, 1.2,
               parse_utc(w["to"].get<std::string>()) + step * 0.45, 1.8, "#0b6b2f", "window",
               "window " + w["from"].get<std::string>() + " .. " + w["to"].get<std::string>());
  return c.svg("Departures and windows", [](double v) {
    const std::string s = format_utc(v);
    return s.size() >= 16 ? s.substr(11, 5) : s;
  });
}

std::string histogram_svg(const std::string& id, const std::string& label,
                          const std::vector<double>& v) {
  std::vector<double> x;
  for (double d : v)
    if (std::isfinite(d)) x.push_back(d);
  Chart c(id, label, "cases", 360, 220);
  if (x.empty()) return "";
  const double lo = *std::min_element(x.begin(), x.end()),
               hi = *std::max_element(x.begin(), x.end());
  const int bins =
      std::clamp(static_cast<int>(std::sqrt(static_cast<double>(x.size()))) + 1, 1, 20);
  const double w = hi > lo ? (hi - lo) / bins : 1.0;
  std::vector<int> n(static_cast<std::size_t>(bins), 0);
  for (double d : x) n[std::min<std::size_t>(static_cast<std::size_t>((d - lo) / w), bins - 1)]++;
  c.extend(lo, 0);
  c.extend(lo + w * bins, *std::max_element(n.begin(), n.end()));
  c.finish_range(false);
  for (int b = 0; b < bins; ++b)
    c.rect(lo + w * b, 0, lo + w * (b + 1), n[b], "#1f77b4", "hist-bar",
           num(lo + w * b) + " .. " + num(lo + w * (b + 1)) + ": " + std::to_string(n[b]));
  return c.svg(label);
}

const char* kStyle = R"(body{font-family:sans-serif;margin:1.5em;color:#222;max-width:1100px}
h1{font-size:1.4em}h2{font-size:1.15em;border-bottom:1px solid #ccc;padding-bottom:.2em}
table{border-collapse:collapse;font-size:.8em}td,th{border:1px solid #ccc;padding:2px 5px;text-align:right}
th{background:#eee}svg text{font-size:11px;font-family:sans-serif}.tick{fill:#555}
.notes{background:#fff6d5;padding:.5em}.kpi-grid{display:flex;flex-wrap:wrap;gap:1em}
.legend span{display:inline-block;margin-right:1em}.sw{display:inline-block;width:1.2em;height:.7em;margin-right:.3em}
)";

}  // namespace

std::string html_report(const OutputsModel& m, const std::vector<std::string>& notes) {
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>ftsim "
      "report: " +
      esc(m.name) + "</title>\n<style>" + kStyle + "</style></head>\n<body>\n";
  h += "<h1 id=\"title\">" + esc(m.study ? "Study " : "Run ") + esc(m.name) + "</h1>\n";
  h += "<p id=\"summary\">" + std::to_string(m.runs.size()) +
       (m.study ? " completed cases" : " run") +
       "; waterway CRS: " + esc(m.crs.empty() ? "none (local frame only)" : m.crs);
  if (m.study && m.study_json.contains("min_ukc_pct") && m.study_json["min_ukc_pct"].is_object()) {
    const auto& u = m.study_json["min_ukc_pct"];
    h += "; minimum gross UKC " + num(u.value("value", kNaN)) + " % of the draft (case " +
         esc(u.value("case", "")) + ", " + esc(u.value("where", "")) + ", " +
         num(u.value("distance_m", kNaN) / 1e3) + " km along)";
  }
  h += ".</p>\n";
  if (!notes.empty()) {
    h += "<div class=\"notes\">";
    for (const auto& n : notes) h += "<p>" + esc(n) + "</p>";
    h += "</div>\n";
  }
  h += "<section id=\"track\"><h2>Track on the waterway</h2>\n<p class=\"legend\"><span><i "
       "class=\"sw\" style=\"background:#444\"></i>planned track</span><span><i class=\"sw\" "
       "style=\"background:#1f77b4\"></i>cases</span><span><i class=\"sw\" "
       "style=\"background:#d00000\"></i>bank contact / grounding</span><span><i class=\"sw\" "
       "style=\"background:#0050a0\"></i>minimum UKC</span></p>\n" +
       track_svg(m) + "</section>\n";
  const double rule =
      m.study_json.contains("ukc_rule_pct") && m.study_json["ukc_rule_pct"].is_number()
          ? m.study_json["ukc_rule_pct"].get<double>()
          : kNaN;
  h += "<section id=\"along-route\"><h2>UKC and cross-track error along the route</h2>\n";
  if (stat(m, "ukc"))
    h += "<p>Per running-distance bin over the cases: median (line), 25-75 %, 5-95 % and "
         "min-max bands (stats/along_route_*.csv).</p>\n";
  h += along_svg(m, "ukc", "along-ukc", "gross UKC [% of draft]", rule);
  h += along_svg(m, "cross_track", "along-cross-track", "cross-track error [m]", kNaN);
  h += "</section>\n";
  std::size_t deps = 0;
  const std::string wsvg = windows_svg(m, deps);
  h += "<section id=\"windows\"><h2>Tidal windows</h2>\n";
  if (wsvg.empty()) {
    h += "<p>A single run: no departures to compare.</p>\n";
  } else {
    h += "<p>" + std::to_string(deps) +
         " departures (green: admissible, red: not; dark green above: the windows";
    if (std::isfinite(rule)) h += " for UKC &gt;= " + num(rule) + " %";
    h += ").</p>\n" + wsvg;
    if (m.study_json.contains("windows")) {
      h += "<ul class=\"window-list\">";
      for (const auto& w : m.study_json["windows"])
        h += "<li class=\"window\">" +
             esc(w["from"].is_string() ? w["from"].get<std::string>() : "?") + " .. " +
             esc(w["to"].is_string() ? w["to"].get<std::string>() : "?") + " (" +
             w["cases"].dump() + " departures)</li>";
      if (m.study_json["windows"].empty()) h += "<li>none</li>";
      h += "</ul>\n";
    }
  }
  h += "</section>\n<section id=\"cases\"><h2>Cases</h2>\n<table id=\"case-table\"><thead><tr>";
  std::vector<double> kpi_ukc, kpi_xte, kpi_rudder;
  if (m.study) {
    for (const auto& c : m.cases.header) h += "<th>" + esc(c) + "</th>";
    h += "</tr></thead><tbody>\n";
    const auto get = [&](std::size_t i, const char* col) {
      const std::string& s = m.cases.rows[i][m.cases.col(col)];
      return s.empty() ? kNaN : std::stod(s);
    };
    for (std::size_t i = 0; i < m.cases.rows.size(); ++i) {
      h += "<tr class=\"case-row\">";
      for (const auto& v : m.cases.rows[i]) h += "<td>" + esc(v) + "</td>";
      h += "</tr>\n";
      if (m.cases.rows[i][m.cases.col("status")] != "ok") continue;
      kpi_ukc.push_back(get(i, "min_ukc [%]"));
      kpi_xte.push_back(get(i, "max_abs_xte [m]"));
      kpi_rudder.push_back(get(i, "max_abs_rudder [deg]"));
    }
  } else {
    h += "<th>id</th><th>departure</th><th>status</th><th>end reason</th><th>min UKC [m]</th>"
         "<th>max |cross-track| [m]</th></tr></thead><tbody>\n";
    for (const auto& r : m.runs) {
      h += "<tr class=\"case-row\"><td>" + esc(r.id) + "</td><td>" + esc(r.departure) +
           "</td><td>" + esc(r.status) + "</td><td>" + esc(r.end_reason) + "</td><td>" +
           num(r.min_ukc_m) + "</td><td>" + num(r.max_abs_xte_m) + "</td></tr>\n";
      double mu = kNaN, mr = kNaN;
      for (double v : r.ukc_pct)
        if (std::isfinite(v) && !(v >= mu)) mu = v;
      for (double v : r.rudder_deg)
        if (std::isfinite(v) && !(std::abs(v) <= mr)) mr = std::abs(v);
      kpi_ukc.push_back(mu);
      kpi_xte.push_back(r.max_abs_xte_m);
      kpi_rudder.push_back(mr);
    }
  }
  h += "</tbody></table></section>\n<section id=\"kpis\"><h2>KPI distributions</h2>\n<div "
       "class=\"kpi-grid\">";
  h += histogram_svg("kpi-min-ukc", "minimum gross UKC [% of draft]", kpi_ukc);
  h += histogram_svg("kpi-max-xte", "max |cross-track error| [m]", kpi_xte);
  h += histogram_svg("kpi-max-rudder", "max |rudder| [deg]", kpi_rudder);
  h +=
      "</div></section>\n<footer><p>Written by ftsim (docs/gis.md).</p></footer>\n</body></html>\n";
  return h;
}

}  // namespace ftsim::cli
