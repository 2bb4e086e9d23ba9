#include "output_model.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ftsim/core/error.hpp"

namespace ftsim::cli {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw InputError(p.string() + ": cannot be read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(p.string() + ": not JSON (" + e.what() + ")");
  }
}

std::vector<double> numbers(const nlohmann::json& a) {
  std::vector<double> v;
  for (const auto& x : a) v.push_back(x.is_number() ? x.get<double>() : kNaN);
  return v;
}

/// The geographic reference and the planned track of a summary.json (the first one read sets
/// them; a later one that disagrees is an error: one folder, one waterway).
void take_geo(OutputsModel& m, const nlohmann::json& sum, const fs::path& file) {
  if (!sum.contains("geo")) return;
  const auto& g = sum["geo"];
  if (g.contains("crs")) {
    const std::string crs = g["crs"].get<std::string>();
    const GeoPoint o{g["frame_origin_lat_deg"].get<double>(),
                     g["frame_origin_lon_deg"].get<double>()};
    if (m.origin && (crs != m.crs || o.lat != m.origin->lat || o.lon != m.origin->lon))
      throw InputError(file.string() + ": its waterway (CRS " + crs +
                       ") differs from the folder's first run (CRS " + m.crs + ")");
    m.crs = crs;
    m.origin = o;
  }
  if (m.plan_north.empty() && g.contains("planned_track")) {
    m.plan_north = numbers(g["planned_track"]["x_m"]);
    m.plan_east = numbers(g["planned_track"]["y_m"]);
  }
}

RunTrack read_run(const fs::path& dir, const std::string& id, OutputsModel& m) {
  RunTrack r;
  r.id = id;
  const nlohmann::json sum = read_json(dir / "summary.json");
  take_geo(m, sum, dir / "summary.json");
  r.departure = sum.value("start_time", "");
  r.status = sum.value("status", "");
  r.end_reason = sum.value("end_reason", "");
  const fs::path tp = dir / "trajectory.csv";
  if (!fs::exists(tp)) throw InputError(tp.string() + ": missing (a run folder of ftsim run)");
  const Trajectory tr = io::read_trajectory_csv(tp.string());
  const auto col = [&](const char* n) {
    return tr.has(n) ? tr.series(n) : std::vector<double>(tr.rows.size(), kNaN);
  };
  r.t = col("time");
  r.north = col("x");
  r.east = col("y");
  r.xte = col("cross_track");
  r.speed_kn = col("speed");
  r.heading_deg = col("heading");
  r.rudder_deg = col("rudder1");
  r.along = col("along_track");
  const auto u = col("ukc"), ub = col("ukc_bow"), us = col("ukc_stern");
  const auto g = col("ukc_gross"), gb = col("ukc_gross_bow"), gs = col("ukc_gross_stern");
  std::size_t imin = 0;
  static const char* const kWhere[] = {"midship", "bow", "stern"};
  int wmin = 0;
  for (std::size_t i = 0; i < tr.rows.size(); ++i) {
    const double c[3] = {u[i], ub[i], us[i]};
    const double cg[3] = {g[i], gb[i], gs[i]};
    int k = 0;
    for (int j = 1; j < 3; ++j)
      if (std::isfinite(c[j]) && !(c[j] >= c[k])) k = j;
    r.ukc.push_back(c[k]);
    r.ukc_pct.push_back(cg[k]);
    if (std::isfinite(c[k]) && !(c[k] >= r.min_ukc_m)) {
      r.min_ukc_m = c[k];
      imin = i;
      wmin = k;
    }
    if (std::isfinite(r.xte[i]) && !(std::abs(r.xte[i]) <= r.max_abs_xte_m))
      r.max_abs_xte_m = std::abs(r.xte[i]);
  }
  if (!r.t.empty() && std::isnan(r.along[0])) {  // no track pilot: the distance sailed
    r.along[0] = 0;
    for (std::size_t i = 1; i < r.t.size(); ++i)
      r.along[i] =
          r.along[i - 1] + std::hypot(r.north[i] - r.north[i - 1], r.east[i] - r.east[i - 1]);
  }
  const fs::path ep = dir / "events.csv";
  if (fs::exists(ep)) {
    const io::CsvTable ev = io::read_csv(ep.string());
    for (std::size_t i = 0; i < ev.rows.size(); ++i) {
      const std::string kind = ev.rows[i][ev.col("kind")];
      if (kind != "bank_contact" && kind != "grounding" && kind != "outside_domain") continue;
      r.events.push_back({ev.number(i, "t [s]"), kind, ev.rows[i][ev.col("detail")],
                          ev.number(i, "x [m]"), ev.number(i, "y [m]")});
    }
  }
  if (std::isfinite(r.min_ukc_m))
    r.events.push_back({r.t[imin], "min_ukc",
                        std::string("minimum UKC of the run (") + kWhere[wmin] + ")", r.north[imin],
                        r.east[imin], r.min_ukc_m});
  return r;
}

RouteStat read_route_stat(const fs::path& p, const std::string& q) {
  const io::CsvTable t = io::read_csv(p.string());
  RouteStat s;
  s.quantity = q;
  const std::string h = t.header.size() > 3 ? t.header[3] : "";
  const auto a = h.find('['), b = h.find(']');
  if (a != std::string::npos && b != std::string::npos && b > a)
    s.unit = h.substr(a + 1, b - a - 1);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto num = [&](std::size_t c) {
      const std::string& x = t.rows[i][c];
      return x.empty() ? kNaN : std::stod(x);
    };
    s.from.push_back(num(0));
    s.to.push_back(num(1));
    s.cases.push_back(num(2));
    s.p5.push_back(num(3));
    s.p25.push_back(num(4));
    s.p50.push_back(num(5));
    s.p75.push_back(num(6));
    s.p95.push_back(num(7));
    s.min.push_back(num(8));
    s.max.push_back(num(9));
  }
  return s;
}

}  // namespace

OutputsModel load_outputs(const std::string& folder) {
  OutputsModel m;
  const fs::path dir(folder);
  m.folder = folder;
  m.name = fs::absolute(dir).lexically_normal().filename().string();
  if (m.name.empty())
    m.name = fs::absolute(dir).lexically_normal().parent_path().filename().string();
  if (!fs::is_directory(dir)) throw InputError(folder + ": no such folder (a run or study folder)");
  if (fs::exists(dir / "study.json")) {
    m.study = true;
    m.study_json = read_json(dir / "study.json");
    m.name = m.study_json.value("study", m.name);
    m.cases = io::read_csv((dir / "cases.csv").string());
    const std::size_t idc = m.cases.col("id"), stc = m.cases.col("status");
    for (std::size_t i = 0; i < m.cases.rows.size(); ++i) {
      if (m.cases.rows[i][stc] != "ok") continue;  // a failed case has no trajectory
      const std::string id = m.cases.rows[i][idc];
      m.runs.push_back(read_run(dir / id, id, m));
    }
    if (fs::exists(dir / "stats" / "windows.csv"))
      m.windows = io::read_csv((dir / "stats" / "windows.csv").string());
    for (const char* q : {"ukc", "cross_track", "rudder", "current_long", "current_lat"}) {
      const fs::path p = dir / "stats" / (std::string("along_route_") + q + ".csv");
      if (fs::exists(p)) m.along_route.push_back(read_route_stat(p, q));
    }
  } else if (fs::exists(dir / "summary.json")) {
    m.runs.push_back(read_run(dir, m.name, m));
  } else {
    throw InputError(folder +
                     ": neither a study folder (study.json) nor a run folder (summary.json)");
  }
  return m;
}

void along_polyline(const std::vector<double>& north, const std::vector<double>& east,
                    const std::vector<double>& s, std::vector<double>& pn,
                    std::vector<double>& pe) {
  pn.clear();
  pe.clear();
  for (double d : s) {
    double acc = 0;
    std::size_t k = 0;
    double fn = north.empty() ? 0 : north.back(), fe = east.empty() ? 0 : east.back();
    if (d <= 0 && !north.empty()) {
      fn = north[0];
      fe = east[0];
    }
    for (k = 1; k < north.size() && d > 0; ++k) {
      const double len = std::hypot(north[k] - north[k - 1], east[k] - east[k - 1]);
      if (acc + len >= d) {
        const double w = len > 0 ? (d - acc) / len : 0;
        fn = north[k - 1] + w * (north[k] - north[k - 1]);
        fe = east[k - 1] + w * (east[k] - east[k - 1]);
        break;
      }
      acc += len;
    }
    pn.push_back(fn);
    pe.push_back(fe);
  }
}

void polyline_part(const std::vector<double>& north, const std::vector<double>& east, double s0,
                   double s1, std::vector<double>& pn, std::vector<double>& pe) {
  std::vector<double> a, b;
  along_polyline(north, east, {s0}, pn, pe);
  double acc = 0;
  for (std::size_t k = 1; k < north.size(); ++k) {
    acc += std::hypot(north[k] - north[k - 1], east[k] - east[k - 1]);
    if (acc > s0 && acc < s1) {
      pn.push_back(north[k]);
      pe.push_back(east[k]);
    }
  }
  along_polyline(north, east, {s1}, a, b);
  pn.push_back(a[0]);
  pe.push_back(b[0]);
}

}  // namespace ftsim::cli
