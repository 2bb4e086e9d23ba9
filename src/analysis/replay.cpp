// Replay of a free-running record through a ship model (analysis/replay.hpp, docs/replay.md).
#include "ftsim/analysis/replay.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include "ftsim/core/error.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/sim/simulation.hpp"

namespace ftsim::analysis {
namespace {

const char* quantity_name(Quantity q) {
  switch (q) {
    case Quantity::Time:
      return "a time";
    case Quantity::Length:
      return "a length";
    case Quantity::Angle:
      return "an angle";
    case Quantity::AngularRate:
      return "a rate of turn";
    case Quantity::Speed:
      return "a speed";
    case Quantity::Rate:
      return "a propeller rate";
  }
  return "a quantity";
}

/// The units each quantity may be given in, with their factor to SI.
const std::map<std::string, double>& units_of(Quantity q) {
  static const std::map<std::string, double> time{{"s", 1.0}};
  static const std::map<std::string, double> length{{"m", 1.0}};
  static const std::map<std::string, double> angle{{"rad", 1.0}, {"deg", units::pi / 180}};
  static const std::map<std::string, double> rate{{"rad/s", 1.0}, {"deg/s", units::pi / 180}};
  static const std::map<std::string, double> speed{{"m/s", 1.0}, {"kn", units::knot}};
  static const std::map<std::string, double> rps{{"rps", 1.0}, {"rpm", 1.0 / 60}};
  switch (q) {
    case Quantity::Time:
      return time;
    case Quantity::Length:
      return length;
    case Quantity::Angle:
      return angle;
    case Quantity::AngularRate:
      return rate;
    case Quantity::Speed:
      return speed;
    case Quantity::Rate:
      return rps;
  }
  return time;
}

std::string list_units(const std::map<std::string, double>& u) {
  std::string s;
  for (const auto& [k, v] : u) s += (s.empty() ? "" : ", ") + k;
  return s;
}

/// Linear interpolation of a sampled series at t (held at the ends). `hint` is the last index
/// found (the callers walk forward in time).
double interp(const std::vector<double>& ts, const std::vector<double>& ys, double t,
              std::size_t& hint) {
  if (t <= ts.front()) return ys.front();
  if (t >= ts.back()) return ys.back();
  if (hint >= ts.size() - 1 || ts[hint] > t) hint = 0;
  while (hint + 1 < ts.size() - 1 && ts[hint + 1] <= t) ++hint;
  const double s = (t - ts[hint]) / (ts[hint + 1] - ts[hint]);
  return ys[hint] + s * (ys[hint + 1] - ys[hint]);
}

/// The record's controls played back as orders (see replay.hpp: recorded angle = actual angle).
class ReplayPilot : public Pilot {
 public:
  ReplayPilot(const ShipModel& ship, const MeasuredRecord& rec, double t0, double lead)
      : ship_(ship), rec_(rec), t0_(t0), lead_(lead) {}
  void start(const Measurement& m, Commands& cmd) override { apply(m.t, 0.0, cmd); }
  void update(const Measurement& m, double dt, Commands& cmd) override { apply(m.t, dt, cmd); }

 private:
  void apply(double t, double dt, Commands& cmd) {
    const double tr = t0_ + t + dt;
    const double delta = interp(rec_.t, rec_.rudder, tr + lead_, hr_);
    for (auto& d : cmd.rudder) d = delta;
    const double n = interp(rec_.t, rec_.rps, tr, hn_);
    ship_.set_main_rps(cmd.rps, n);
  }
  const ShipModel& ship_;
  const MeasuredRecord& rec_;
  double t0_, lead_;
  std::size_t hr_ = 0, hn_ = 0;
};

/// The run's environment with the record's true wind (interpolated through its components, so
/// a direction crossing north does not sweep through south).
class RecordedWind : public Environment {
 public:
  RecordedWind(const Environment& base, const MeasuredRecord& rec, double t0)
      : base_(base), rec_(rec), t0_(t0) {
    for (std::size_t i = 0; i < rec.t.size(); ++i) {
      wn_.push_back(rec.wind_speed[i] * std::cos(rec.wind_from[i]));
      we_.push_back(rec.wind_speed[i] * std::sin(rec.wind_from[i]));
    }
  }
  void sample_into(double t, const Vec6& eta, const Vec6& nu, const Particulars& ship,
                   const SampleNeeds& needs, EnvironmentSample& out) const override {
    base_.sample_into(t, eta, nu, ship, needs, out);
    std::size_t h = 0;
    const double n = interp(rec_.t, wn_, t0_ + t, h), e = interp(rec_.t, we_, t0_ + t, h);
    out.wind_speed = std::hypot(n, e);
    out.wind_from = out.wind_speed > 0 ? units::wrap_2pi(std::atan2(e, n)) : 0.0;
  }

 private:
  const Environment& base_;
  const MeasuredRecord& rec_;
  double t0_;
  std::vector<double> wn_, we_;
};

double median_step(const std::vector<double>& t) {
  std::vector<double> d;
  d.reserve(t.size());
  for (std::size_t i = 1; i < t.size(); ++i) d.push_back(t[i] - t[i - 1]);
  std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

}  // namespace

ColumnRef parse_column_ref(const std::string& text, const std::string& option, Quantity q) {
  ColumnRef c;
  c.option = option;
  const auto colon = text.rfind(':');
  c.name = colon == std::string::npos ? text : text.substr(0, colon);
  if (colon != std::string::npos) c.unit = text.substr(colon + 1);
  auto trim = [](std::string& s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.erase(0, 1);
  };
  trim(c.name);
  trim(c.unit);
  if (c.name.empty())
    throw InputError({"command line", 0, option},
                     "empty column name in '" + text + "' (expected NAME or NAME:UNIT)");
  const auto& u = units_of(q);
  if (colon != std::string::npos) {
    const auto it = u.find(c.unit);
    if (it == u.end()) {
      std::set<std::string> all;
      for (const auto& [k, v] : u) all.insert(k);
      std::string hint = io::nearest_name(c.unit, all);
      throw InputError({"command line", 0, option},
                       "unit '" + c.unit + "' is not a unit of " + quantity_name(q) +
                           " (expected one of " + list_units(u) + ")" +
                           (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
    }
    c.to_si = it->second;
  }
  return c;
}

namespace {
struct KeySpec {
  const char* key;
  const char* option;
  Quantity q;
  bool required;
};
constexpr KeySpec kKeys[] = {{"time", "--time", Quantity::Time, true},
                             {"x", "--x", Quantity::Length, true},
                             {"y", "--y", Quantity::Length, true},
                             {"heading", "--heading", Quantity::Angle, true},
                             {"u", "--u", Quantity::Speed, true},
                             {"v", "--v", Quantity::Speed, true},
                             {"r", "--r", Quantity::AngularRate, true},
                             {"rudder", "--rudder", Quantity::Angle, true},
                             {"rps", "--rps", Quantity::Rate, true},
                             {"wind_speed", "--wind-speed", Quantity::Speed, false},
                             {"wind_from", "--wind-from", Quantity::Angle, false}};
}  // namespace

MappingEntries read_mapping_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path, 0, ""}, "cannot open the mapping file");
  std::set<std::string> known{"rudder_positive_port"};
  for (const auto& k : kKeys) known.insert(k.key);
  MappingEntries e;
  std::set<std::string> seen;
  std::string line;
  int n = 0;
  auto trim = [](std::string s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.erase(0, 1);
    return s;
  };
  while (std::getline(in, line)) {
    ++n;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto eq = t.find('=');
    if (eq == std::string::npos)
      throw InputError({path, n, ""}, "expected 'key = value', found '" + t + "'");
    const std::string key = trim(t.substr(0, eq)), value = trim(t.substr(eq + 1));
    if (!known.count(key)) {
      const std::string hint = io::nearest_name(key, known);
      throw InputError({path, n, key}, "unknown mapping key '" + key + "'" +
                                           (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
    }
    if (!seen.insert(key).second)
      throw InputError({path, n, key}, "mapping key '" + key + "' given twice");
    if (key == "rudder_positive_port") {
      if (value != "true" && value != "false")
        throw InputError({path, n, key}, "expected true or false, found '" + value + "'");
      e.rudder_positive_port = value == "true";
      continue;
    }
    e.columns[key] = value;
    e.where[key] = {path, n, key};
  }
  return e;
}

RecordMapping make_mapping(const MappingEntries& e) {
  RecordMapping m;
  std::map<std::string, ColumnRef> refs;
  for (const auto& k : kKeys) {
    const auto it = e.columns.find(k.key);
    if (it == e.columns.end()) {
      if (k.required)
        throw InputError({"command line", 0, k.option},
                         std::string("no record column given for ") + k.key + " (" + k.option +
                             " NAME[:UNIT], or '" + k.key + " = ...' in a mapping file)");
      continue;
    }
    try {
      refs[k.key] = parse_column_ref(it->second, k.option, k.q);
    } catch (const InputError& err) {
      const auto w = e.where.find(k.key);
      if (w == e.where.end()) throw;
      throw InputError(w->second, err.message());
    }
  }
  m.time = refs.at("time");
  m.x = refs.at("x");
  m.y = refs.at("y");
  m.heading = refs.at("heading");
  m.u = refs.at("u");
  m.v = refs.at("v");
  m.r = refs.at("r");
  m.rudder = refs.at("rudder");
  m.rps = refs.at("rps");
  if (refs.count("wind_speed")) m.wind_speed = refs.at("wind_speed");
  if (refs.count("wind_from")) m.wind_from = refs.at("wind_from");
  if (m.wind_speed.has_value() != m.wind_from.has_value())
    throw InputError({"command line", 0, m.wind_speed ? "--wind-from" : "--wind-speed"},
                     "the wind needs both --wind-speed and --wind-from");
  m.rudder_positive_port = e.rudder_positive_port;
  return m;
}

RecordMapping esso_osaka_mapping() {
  RecordMapping m;
  m.time = parse_column_ref("t [s]", "--time", Quantity::Time);
  m.x = parse_column_ref("x_position_mid [m]", "--x", Quantity::Length);
  m.y = parse_column_ref("y_position_mid [m]", "--y", Quantity::Length);
  m.heading = parse_column_ref("psi_hat [rad]:rad", "--heading", Quantity::Angle);
  m.u = parse_column_ref("u_velo [m/s]:m/s", "--u", Quantity::Speed);
  m.v = parse_column_ref("vm_velo [m/s]:m/s", "--v", Quantity::Speed);
  m.r = parse_column_ref("r_angvelo [rad/s]:rad/s", "--r", Quantity::AngularRate);
  m.rudder = parse_column_ref("delta_rudder [rad]:rad", "--rudder", Quantity::Angle);
  m.rps = parse_column_ref("n_prop [rps]:rps", "--rps", Quantity::Rate);
  m.wind_speed = parse_column_ref("wind_velo_true [m/s]:m/s", "--wind-speed", Quantity::Speed);
  m.wind_from = parse_column_ref("wind_dir_true [rad]:rad", "--wind-from", Quantity::Angle);
  return m;
}

MeasuredRecord read_record(const std::string& csv_path, const RecordMapping& m) {
  const io::CsvTable tab = io::read_csv(csv_path);
  std::set<std::string> names(tab.header.begin(), tab.header.end());
  auto column = [&](const ColumnRef& c) {
    auto it = std::find(tab.header.begin(), tab.header.end(), c.name);
    // NAME also finds a header "NAME [unit]" (ftsim's own CSVs), when no header is NAME itself.
    if (it == tab.header.end())
      it = std::find_if(tab.header.begin(), tab.header.end(), [&](const std::string& h) {
        return h.size() > c.name.size() + 3 &&
               h.compare(0, c.name.size() + 2, c.name + " [") == 0 && h.back() == ']';
      });
    if (it == tab.header.end()) {
      const std::string hint = io::nearest_name(c.name, names);
      throw InputError({csv_path, 1, c.option},
                       "no column '" + c.name + "' in the record" +
                           (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
    }
    const auto k = static_cast<std::size_t>(it - tab.header.begin());
    std::vector<double> out;
    out.reserve(tab.rows.size());
    for (std::size_t i = 0; i < tab.rows.size(); ++i) {
      const std::string& cell = k < tab.rows[i].size() ? tab.rows[i][k] : std::string();
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (cell.empty() || end == cell.c_str() || *end != '\0' || !std::isfinite(v))
        throw InputError({csv_path, static_cast<int>(i + 2), c.name},
                         "'" + cell + "' is not a finite number");
      out.push_back(v * c.to_si);
    }
    return out;
  };
  if (m.wind_speed.has_value() != m.wind_from.has_value())
    throw InputError({"command line", 0, m.wind_speed ? "--wind-speed" : "--wind-from"},
                     "the wind needs both --wind-speed and --wind-from");
  MeasuredRecord r;
  r.file = csv_path;
  r.t = column(m.time);
  r.x = column(m.x);
  r.y = column(m.y);
  r.heading = column(m.heading);
  // Unwrapped (records often wrap at +-180 or 0/360 deg): heading errors and plots stay continuous.
  for (std::size_t i = 1; i < r.heading.size(); ++i)
    r.heading[i] = r.heading[i - 1] + units::wrap_pi(r.heading[i] - r.heading[i - 1]);
  r.u = column(m.u);
  r.v = column(m.v);
  r.r = column(m.r);
  r.rudder = column(m.rudder);
  if (m.rudder_positive_port)
    for (double& d : r.rudder) d = -d;
  r.rps = column(m.rps);
  if (m.wind_speed) {
    r.wind_speed = column(*m.wind_speed);
    r.wind_from = column(*m.wind_from);
  }
  if (r.t.size() < 2) throw InputError({csv_path, 0, ""}, "the record has fewer than 2 rows");
  for (std::size_t i = 1; i < r.t.size(); ++i)
    if (!(r.t[i] > r.t[i - 1]))
      throw InputError({csv_path, static_cast<int>(i + 2), m.time.name},
                       "time does not increase (" + std::to_string(r.t[i]) + " s after " +
                           std::to_string(r.t[i - 1]) + " s)");
  return r;
}

ReplayErrors replay_errors(const Trajectory& c, double from, double to) {
  ReplayErrors e;
  e.t_from = from;
  e.t_to = to;
  const auto it = c.col("time"), ix = c.col("position_error");
  const auto um = c.col("u_measured"), us = c.col("u_simulated");
  const auto vm = c.col("v_measured"), vs = c.col("v_simulated");
  const auto rm = c.col("r_measured"), rs = c.col("r_simulated");
  const auto hm = c.col("heading_measured"), hs = c.col("heading_simulated");
  double su = 0, sv = 0, sr = 0, sh = 0;
  for (const auto& row : c.rows) {
    if (row[it] < from - 1e-9 || row[it] > to + 1e-9) continue;
    ++e.samples;
    su += std::pow(row[us] - row[um], 2);
    sv += std::pow(row[vs] - row[vm], 2);
    sr += std::pow(row[rs] - row[rm], 2);
    sh += std::pow(units::to_deg(units::wrap_pi(units::deg(row[hs] - row[hm]))), 2);
    e.max_position_error_m = std::max(e.max_position_error_m, row[ix]);
    e.end_position_error_m = row[ix];
  }
  if (e.samples == 0)
    throw InputError("no record sample in the window " + std::to_string(from) + " s .. " +
                     std::to_string(to) + " s");
  const double n = e.samples;
  e.rmse_u_m_s = std::sqrt(su / n);
  e.rmse_v_m_s = std::sqrt(sv / n);
  e.rmse_r_deg_s = std::sqrt(sr / n);
  e.rmse_heading_deg = std::sqrt(sh / n);
  return e;
}

ReplayResult replay(const ShipModel& ship, const Environment& env, const MeasuredRecord& rec,
                    const ReplayOptions& opt) {
  const double t0 = rec.t.front(), t1 = rec.t.back();
  if (opt.from || opt.to) {
    const double a = opt.from.value_or(t0), b = opt.to.value_or(t1);
    if (!(a < b) || a < t0 - 1e-9 || b > t1 + 1e-9)
      throw InputError({"command line", 0, "--from/--to"},
                       "window " + std::to_string(a) + " s .. " + std::to_string(b) +
                           " s is not inside the record (" + std::to_string(t0) + " s .. " +
                           std::to_string(t1) + " s) or is empty");
  }
  ReplayResult res;
  const double step = median_step(rec.t);
  if (opt.dt) {
    if (!(*opt.dt > 0) || !std::isfinite(*opt.dt))
      throw InputError({"command line", 0, "--dt"}, "the tick must be positive");
    res.dt = *opt.dt;
  } else {
    res.dt = step / std::ceil(step / default_dt(ship.particulars) - 1e-9);
  }
  SimConfig cfg;
  cfg.dt = res.dt;
  cfg.control_every = 1;
  cfg.output_every = 1;
  cfg.t_max = t1 - t0;
  cfg.record_forces = false;
  cfg.stop_on_grounding = false;
  cfg.stop_on_bank_contact = false;
  cfg.stop_outside_domain = false;
  cfg.max_rows = 50'000'000;

  InitialCondition init;
  init.state.eta[0] = rec.x.front();
  init.state.eta[1] = rec.y.front();
  init.state.eta[kYaw] = rec.heading.front();
  init.state.nu[kSurge] = rec.u.front();
  init.state.nu[kSway] = rec.v.front();
  init.state.nu[kYaw] = rec.r.front();
  init.actuators.rudder.assign(ship.rudders.size(), rec.rudder.front());
  init.actuators.rps.assign(ship.propellers.size(), 0.0);
  ship.set_main_rps(init.actuators.rps, rec.rps.front());
  if (ship.has_cpp())
    throw InputError("replay: ship '" + ship.source_dir +
                     "' has controllable-pitch propellers; the record gives propeller rates");

  const double delay = ship.rudders.empty() ? 0.0 : ship.rudders.front().delay;
  ReplayPilot pilot(ship, rec, t0, delay);
  std::unique_ptr<RecordedWind> wind;
  if (!rec.wind_speed.empty()) wind = std::make_unique<RecordedWind>(env, rec, t0);
  const Simulation sim(ship, wind ? static_cast<const Environment&>(*wind) : env, cfg);
  RunResult run = sim.run(init, pilot);
  res.end_reason = run.end_reason;
  res.failure = run.failure;
  res.warnings = run.warnings;

  // The simulated rows at the record's times (linear between ticks).
  const Trajectory& tr = run.trajectory;
  const auto st = tr.series("time"), sx = tr.series("x"), sy = tr.series("y"),
             sh = tr.series("heading"), su = tr.series("u"), sv = tr.series("v"),
             sr = tr.series("r");
  const std::string rudder_col =
      ship.rudders.empty() ? "" : "rudder" + std::to_string(ship.rudders.front().id);
  const std::string rps_col =
      ship.propellers.empty() ? "" : "n" + std::to_string(ship.propellers.front().id);
  const auto sd = rudder_col.empty() ? std::vector<double>(st.size(), 0.0) : tr.series(rudder_col);
  const auto sn = rps_col.empty() ? std::vector<double>(st.size(), 0.0) : tr.series(rps_col);
  // Unwrapped simulated heading (deg) so that interpolation never crosses the 0/360 seam.
  std::vector<double> shu(sh);
  for (std::size_t i = 1; i < shu.size(); ++i)
    shu[i] = shu[i - 1] + units::to_deg(units::wrap_pi(units::deg(sh[i] - sh[i - 1])));

  res.comparison.columns = {{"time", "s"},
                            {"x_measured", "m"},
                            {"y_measured", "m"},
                            {"x_simulated", "m"},
                            {"y_simulated", "m"},
                            {"position_error", "m"},
                            {"heading_measured", "deg"},
                            {"heading_simulated", "deg"},
                            {"u_measured", "m/s"},
                            {"u_simulated", "m/s"},
                            {"v_measured", "m/s"},
                            {"v_simulated", "m/s"},
                            {"r_measured", "deg/s"},
                            {"r_simulated", "deg/s"},
                            {"rudder_measured", "deg"},
                            {"rudder_simulated", "deg"},
                            {"rps_measured", "rps"},
                            {"rps_simulated", "rps"}};
  std::size_t h = 0;
  int lag_samples = 0;
  const double t_end = st.empty() ? 0.0 : st.back();
  const double heading0 = units::to_deg(rec.heading.front());
  for (std::size_t i = 0; i < rec.t.size(); ++i) {
    const double ts = rec.t[i] - t0;
    if (ts > t_end + 1e-9) break;
    auto at = [&](const std::vector<double>& s) { return interp(st, s, ts, h); };
    const double x = at(sx), y = at(sy);
    // Simulated heading continued from the record's (possibly unwrapped) initial value.
    const double hs = heading0 + (at(shu) - shu.front());
    const double d_sim = at(sd), n_sim = at(sn) / 60.0;
    if (std::abs(units::deg(d_sim) - rec.rudder[i]) > units::deg(0.5)) ++lag_samples;
    res.comparison.rows.push_back(
        {rec.t[i], rec.x[i], rec.y[i], x, y, std::hypot(x - rec.x[i], y - rec.y[i]),
         units::to_deg(rec.heading[i]), hs, rec.u[i], at(su), rec.v[i], at(sv),
         units::to_deg(rec.r[i]), at(sr), units::to_deg(rec.rudder[i]), d_sim, rec.rps[i], n_sim});
  }
  if (lag_samples > 0)
    res.warnings.push_back(std::to_string(lag_samples) + " of " +
                           std::to_string(res.comparison.rows.size()) +
                           " record samples: the simulated rudder is more than 0.5 deg from the "
                           "recorded angle (the ship's steering gear is slower than the record, or "
                           "the record exceeds max_angle)");
  if (res.comparison.rows.size() < rec.t.size() && res.failure.empty())
    res.warnings.push_back("the run ended at " + std::to_string(t0 + t_end) +
                           " s, before the record's end (" + res.end_reason + ")");
  if (res.comparison.rows.empty()) throw SimulationError("replay produced no rows");
  res.errors = replay_errors(res.comparison, t0, res.comparison.rows.back()[0]);
  if (opt.from || opt.to)
    res.window = replay_errors(res.comparison, opt.from.value_or(t0), opt.to.value_or(t1));
  return res;
}

}  // namespace ftsim::analysis
