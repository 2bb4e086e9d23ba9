// Output-error fit of a ship to free-running records by multiple shooting (analysis/fit.hpp,
// docs/fit.md).
#include "ftsim/analysis/fit.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>
#include <sstream>
#include <thread>

#include "ftsim/core/error.hpp"
#include "ftsim/core/path_checks.hpp"
#include "ftsim/core/text.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/io/xml_dialect.hpp"
#include "ftsim/record/safe_output.hpp"
#include "ftsim/shipfile/ship_loader.hpp"

namespace ftsim::analysis {

namespace fs = std::filesystem;
using text::lower;
using text::resolve;

namespace {

std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.erase(0, 1);
  return s;
}

std::vector<std::string> split_ws(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

RowSelect parse_rows_cell(const std::string& text, const SourceLocation& where) {
  RowSelect r;
  const std::string s = lower(trim(text));
  if (s.empty() || s == "all" || s == "-") return r;
  const auto colon = s.find(':');
  const std::string kind = s.substr(0, colon);
  if (colon == std::string::npos || (kind != "taper" && kind != "at"))
    throw InputError(where, "rows must be all, taper:A or at:V (got '" + text + "')");
  r.kind = kind == "taper" ? RowSelect::Kind::Taper : RowSelect::Kind::At;
  r.value = io::parse_real(s.substr(colon + 1), where);
  if (r.kind == RowSelect::Kind::Taper && !(r.value > 0))
    throw InputError(where, "taper:A needs A > 0");
  return r;
}

/// Every <component> of ship.xml of a type.
std::vector<io::XmlSection*> components_of(io::XmlSection& ship, const std::string& type) {
  std::vector<io::XmlSection*> out;
  for (auto& s : ship.sections)
    if (lower(s.tag) == "component" && s.attribute("type") == type) out.push_back(&s);
  return out;
}

std::set<std::string> component_types(const io::XmlSection& ship) {
  std::set<std::string> t;
  for (const auto& s : ship.sections)
    if (lower(s.tag) == "component")
      if (const auto a = s.attribute("type")) t.insert(*a);
  return t;
}

/// Scale coeff `name` of every component of `type`; the number scaled.
int scale_coeff(io::XmlSection& ship, const FitParameter& p, double f) {
  int n = 0;
  for (auto* c : components_of(ship, p.component))
    for (auto& k : c->coeffs)
      if (k.name == p.coeff) {
        const double v = io::parse_real(k.value, {c->file, k.line, k.name});
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.10g", v * f);
        k.value = buf;
        ++n;
      }
  return n;
}

std::string fmt(double v, const char* f = "%.6g") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

/// One multiple-shooting segment: a slice of a record, started from its first sample.
struct Segment {
  MeasuredRecord rec;
  std::size_t record = 0;  // index into the spec's records
};

MeasuredRecord slice(const MeasuredRecord& r, std::size_t a, std::size_t n) {
  MeasuredRecord s;
  s.file = r.file;
  auto cut = [&](const std::vector<double>& v) {
    return v.empty() ? v
                     : std::vector<double>(v.begin() + static_cast<long>(a),
                                           v.begin() + static_cast<long>(a + n));
  };
  s.t = cut(r.t);
  s.x = cut(r.x);
  s.y = cut(r.y);
  s.heading = cut(r.heading);
  s.u = cut(r.u);
  s.v = cut(r.v);
  s.r = cut(r.r);
  s.rudder = cut(r.rudder);
  s.rps = cut(r.rps);
  s.wind_speed = cut(r.wind_speed);
  s.wind_from = cut(r.wind_from);
  return s;
}

double median_step(const std::vector<double>& t) {
  std::vector<double> d;
  for (std::size_t i = 1; i < t.size(); ++i) d.push_back(t[i] - t[i - 1]);
  std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

std::vector<Segment> make_segments(const FitSpec& spec, const MeasuredRecord& r, std::size_t k) {
  std::vector<Segment> out;
  const double step = median_step(r.t);
  const auto n = static_cast<std::size_t>(std::lround(spec.segment_s / step)) + 1;
  const auto every =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(spec.segment_every_s / step)));
  for (std::size_t a = 0; a + n <= r.t.size(); a += every) {
    bool ok = true;
    double speed = 0;
    for (std::size_t j = a; j < a + n && ok; ++j) {
      if (j > a && r.t[j] - r.t[j - 1] > 1.5 * step) ok = false;
      speed += std::hypot(r.u[j], r.v[j]) / static_cast<double>(n);
    }
    if (!ok || speed < spec.min_speed) continue;
    out.push_back({slice(r, a, n), k});
  }
  return out;
}

/// The data of a fit: the records read, their segments, the base ship files and environment.
struct Problem {
  const FitSpec* spec = nullptr;
  ShipFiles base;
  std::vector<MeasuredRecord> records;
  std::vector<Segment> segments;
  std::vector<std::size_t> offsets;  // first residual of each segment
  std::size_t residuals = 0;
  std::unique_ptr<Environment> env;
  int per_sample = 4;
  std::set<std::size_t> excluded;  // records left out (leave-one-out)
  int threads = 2;
  std::shared_ptr<std::atomic<int>> evaluations = std::make_shared<std::atomic<int>>(0);

  std::shared_ptr<const ShipModel> ship(const std::vector<double>& f) const {
    return ship_from_files(fitted_files(*spec, base, f), spec->output_ship);
  }

  /// Weighted residuals of segment s with `ship` into out (per_sample x (n - 1) values).
  void segment_residuals(const ShipModel& ship, const Segment& s, double* out) const {
    const std::size_t n = s.rec.t.size() - 1;
    const std::size_t m = n * static_cast<std::size_t>(per_sample);
    ReplayOptions o;
    o.dt = spec->dt;
    ReplayResult rr;
    bool ok = true;
    try {
      rr = replay(ship, *env, s.rec, o);
      ok = rr.failure.empty() && rr.comparison.rows.size() == s.rec.t.size();
    } catch (const SimulationError&) {
      ok = false;
    }
    if (!ok) {
      // A run that went wrong: a large finite residual (the optimiser steps back).
      for (std::size_t i = 0; i < m; ++i) out[i] = 1e3;
      return;
    }
    const auto& c = rr.comparison;
    const auto us = c.col("u_simulated"), vs = c.col("v_simulated"), rs = c.col("r_simulated"),
               hs = c.col("heading_simulated");
    const double nr = units::to_deg(spec->noise_r), nh = units::to_deg(spec->noise_heading);
    for (std::size_t i = 1; i <= n; ++i) {
      const auto& row = c.rows[i];
      double* o2 = out + (i - 1) * static_cast<std::size_t>(per_sample);
      o2[0] = (row[us] - s.rec.u[i]) / spec->noise_u;
      o2[1] = (row[vs] - s.rec.v[i]) / spec->noise_v;
      o2[2] = (row[rs] - units::to_deg(s.rec.r[i])) / nr;
      if (per_sample == 4)
        o2[3] = units::to_deg(units::wrap_pi(units::deg(row[hs]) - s.rec.heading[i])) / nh;
      for (int q = 0; q < per_sample; ++q)
        if (!std::isfinite(o2[q])) o2[q] = 1e3;
    }
  }

  /// All residuals at ln-factors x (segments of excluded records give 0).
  bool residuals_at(const double* x, double* out) const {
    const std::size_t np = spec->parameters.size();
    std::vector<double> f(np);
    for (std::size_t k = 0; k < np; ++k) f[k] = std::exp(x[k]);
    std::shared_ptr<const ShipModel> sh;
    try {
      sh = ship(f);
    } catch (const InputError&) {
      return false;
    }
    ++*evaluations;
    auto work = [&](std::size_t from, std::size_t step) {
      for (std::size_t s = from; s < segments.size(); s += step) {
        double* o = out + offsets[s];
        if (excluded.count(segments[s].record)) {
          const std::size_t m =
              (segments[s].rec.t.size() - 1) * static_cast<std::size_t>(per_sample);
          std::fill(o, o + m, 0.0);
          continue;
        }
        segment_residuals(*sh, segments[s], o);
      }
    };
    const auto nt = static_cast<std::size_t>(std::max(1, threads));
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < nt; ++t) pool.emplace_back(work, t, nt);
    work(0, nt);
    for (auto& t : pool) t.join();
    return true;
  }
};

/// The whole multiple-shooting residual vector as one Ceres cost function; its Jacobian by
/// finite differences in ln f with a fixed step.
class ShootingCost : public ceres::CostFunction {
 public:
  explicit ShootingCost(const Problem& p) : p_(p) {
    set_num_residuals(static_cast<int>(p.residuals));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(p.spec->parameters.size()));
  }
  bool Evaluate(double const* const* x, double* res, double** jac) const override {
    if (!p_.residuals_at(x[0], res)) return false;
    if (!jac || !jac[0]) return true;
    const std::size_t np = p_.spec->parameters.size(), m = p_.residuals;
    const double h = p_.spec->step;
    std::vector<double> xp(x[0], x[0] + np), rp(m), rm(m);
    for (std::size_t k = 0; k < np; ++k) {
      xp[k] = x[0][k] + h;
      if (!p_.residuals_at(xp.data(), rp.data())) return false;
      if (p_.spec->central) {
        xp[k] = x[0][k] - h;
        if (!p_.residuals_at(xp.data(), rm.data())) return false;
      }
      xp[k] = x[0][k];
      for (std::size_t i = 0; i < m; ++i)
        jac[0][i * np + k] = p_.spec->central ? (rp[i] - rm[i]) / (2 * h) : (rp[i] - res[i]) / h;
    }
    return true;
  }

 private:
  const Problem& p_;
};

/// Weak prior: sqrt(w) x_k towards the base ship.
struct PriorCost {
  double s;
  int n;
  bool operator()(double const* const* x, double* r) const {
    for (int k = 0; k < n; ++k) r[k] = s * x[0][k];
    return true;
  }
};

struct Solved {
  std::vector<double> x;
  double cost0 = 0, cost = 0;
  int iterations = 0;
  std::string termination;
};

struct Progress : ceres::IterationCallback {
  std::ostream* out;
  explicit Progress(std::ostream* o) : out(o) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    *out << "fit: iteration " << s.iteration << " cost " << s.cost
         << (s.step_is_successful ? "" : " (step rejected)") << "\n";
    out->flush();
    return ceres::SOLVER_CONTINUE;
  }
};

Solved solve(const Problem& p, std::vector<double> x, int max_iterations,
             std::ostream* progress = nullptr) {
  const int np = static_cast<int>(x.size());
  ceres::Problem problem;
  problem.AddResidualBlock(new ShootingCost(p), nullptr, x.data());
  if (p.spec->prior_weight > 0) {
    auto* prior = new ceres::DynamicNumericDiffCostFunction<PriorCost>(
        new PriorCost{std::sqrt(p.spec->prior_weight), np});
    prior->AddParameterBlock(np);
    prior->SetNumResiduals(np);
    problem.AddResidualBlock(prior, nullptr, x.data());
  }
  for (int k = 0; k < np; ++k) {
    problem.SetParameterLowerBound(x.data(), k, std::log(p.spec->parameters[k].lower));
    problem.SetParameterUpperBound(x.data(), k, std::log(p.spec->parameters[k].upper));
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = max_iterations;
  so.function_tolerance = 1e-6;
  so.parameter_tolerance = 1e-5;
  so.gradient_tolerance = 1e-10;
  so.logging_type = ceres::SILENT;
  so.num_threads = 1;
  Progress cb(progress);
  if (progress) so.callbacks.push_back(&cb);
  ceres::Solver::Summary sum;
  ceres::Solve(so, &problem, &sum);
  if (!sum.IsSolutionUsable()) throw SimulationError("fit did not converge: " + sum.BriefReport());
  return {x, sum.initial_cost, sum.final_cost, static_cast<int>(sum.iterations.size()) - 1,
          ceres::TerminationTypeToString(sum.termination_type)};
}

double cost_at(const Problem& p, const std::vector<double>& x) {
  std::vector<double> r(p.residuals);
  if (!p.residuals_at(x.data(), r.data())) return std::numeric_limits<double>::quiet_NaN();
  double c = 0;
  for (double v : r) c += v * v;
  for (double v : x) c += p.spec->prior_weight * v * v;
  return 0.5 * c;
}

Problem make_problem(const FitSpec& spec, int threads, std::ostream* progress) {
  Problem p;
  p.spec = &spec;
  p.threads = threads;
  p.per_sample = spec.fit_heading ? 4 : 3;
  p.base = load_ship_files(spec.base_ship);
  const auto base_ship = load_ship(spec.base_ship);
  p.env = make_environment(EnvironmentSpec{}, base_ship->particulars);
  for (std::size_t k = 0; k < spec.records.size(); ++k) {
    p.records.push_back(read_record(spec.records[k].file, spec.mapping));
    if (spec.records[k].holdout) continue;
    for (auto& s : make_segments(spec, p.records.back(), k)) p.segments.push_back(std::move(s));
  }
  if (p.segments.empty())
    throw InputError({spec.file, 0, "records"},
                     "no segment of the fit records is long enough and faster than min_speed");
  for (const auto& s : p.segments) {
    p.offsets.push_back(p.residuals);
    p.residuals += (s.rec.t.size() - 1) * static_cast<std::size_t>(p.per_sample);
  }
  if (progress)
    *progress << "fit: " << p.segments.size() << " segments, " << p.residuals << " residuals, "
              << spec.parameters.size() << " parameters\n";
  return p;
}

ReplayErrors replay_whole(const ShipModel& ship, const Environment& env, const MeasuredRecord& r,
                          const FitSpec& spec) {
  ReplayOptions o;
  o.dt = spec.dt;
  return replay(ship, env, r, o).errors;
}

}  // namespace

std::string FitParameter::target() const {
  return table ? table->file + ":" + table->table : component + "." + coeff;
}

// ------------------------------------------------------------------ spec

FitSpec read_fit_spec(const std::string& path) {
  if (!paths::is_file(path)) throw InputError({path, 0, ""}, "fit spec not found");
  const io::XmlSection x = io::load_xml(path);
  io::expect_root(x, {"fit"});
  FitSpec spec;
  spec.file = path;
  const std::string base = fs::path(path).parent_path().string();
  io::reading(x, [&] {
    spec.name = x.attribute("name").value_or(fs::path(path).stem().string());
    spec.base_ship = resolve(base, x.string("base_ship"));
    if (!paths::is_file((fs::path(spec.base_ship) / "ship.xml").string()))
      throw InputError(x.where(x.require("base_ship")),
                       "base ship '" + spec.base_ship + "' has no ship.xml");
    spec.output_ship = resolve(base, x.string("output_ship"));
    spec.mapping_file = resolve(base, x.string("mapping"));
    if (!paths::is_file(spec.mapping_file))
      throw InputError(x.where(x.require("mapping")),
                       "mapping file '" + spec.mapping_file + "' not found");
    spec.mapping = make_mapping(read_mapping_file(spec.mapping_file));
    auto positive = [&](const char* name, double& v, const char* si, const char* def) {
      if (!x.has(name)) return;
      v = x.real(name, si, def);
      if (!(v > 0)) throw InputError(x.where(x.require(name)), std::string(name) + " must be > 0");
    };
    positive("segment", spec.segment_s, "s", "s");
    positive("segment_every", spec.segment_every_s, "s", "s");
    if (x.has("min_speed")) {
      spec.min_speed = x.real("min_speed", "m/s", "m/s");
      if (!(spec.min_speed >= 0))
        throw InputError(x.where(x.require("min_speed")), "min_speed must be >= 0");
    }
    positive("noise_u", spec.noise_u, "m/s", "m/s");
    positive("noise_v", spec.noise_v, "m/s", "m/s");
    positive("noise_r", spec.noise_r, "rad/s", "deg/s");
    positive("noise_heading", spec.noise_heading, "rad", "deg");
    if (x.has("fit_heading")) {
      const std::string v = lower(x.string("fit_heading"));
      if (v != "true" && v != "false")
        throw InputError(x.where(x.require("fit_heading")), "fit_heading must be true or false");
      spec.fit_heading = v == "true";
    }
    spec.prior_weight = x.real_or("prior_weight", spec.prior_weight);
    if (!(spec.prior_weight >= 0))
      throw InputError(x.where(x.require("prior_weight")), "prior_weight must be >= 0");
    if (x.has("dt")) {
      double dt = 0;
      positive("dt", dt, "s", "s");
      spec.dt = dt;
    }
    spec.max_iterations = static_cast<int>(x.integer_or("max_iterations", spec.max_iterations));
    if (spec.max_iterations < 0)
      throw InputError(x.where(x.require("max_iterations")), "max_iterations must be >= 0");
    spec.loo_iterations = static_cast<int>(x.integer_or("loo_iterations", spec.loo_iterations));
    if (spec.loo_iterations < 0)
      throw InputError(x.where(x.require("loo_iterations")), "loo_iterations must be >= 0");
    if (x.has("derivatives")) {
      const std::string d = lower(x.string("derivatives"));
      if (d != "forward" && d != "central")
        throw InputError(x.where(x.require("derivatives")),
                         "derivatives must be forward or central (got '" + d + "')");
      spec.central = d == "central";
    }
    positive("step", spec.step, "-", "");
    if (x.has("leave_one_out")) {
      const std::string v = lower(x.string("leave_one_out"));
      if (v != "true" && v != "false")
        throw InputError(x.where(x.require("leave_one_out")),
                         "leave_one_out must be true or false");
      spec.leave_one_out = v == "true";
    }

    const ShipFiles files = load_ship_files(spec.base_ship);
    const std::set<std::string> types = component_types(files.at("ship.xml"));
    const io::XmlTable& pt = x.require_table("parameters");
    std::set<std::string> names;
    for (std::size_t r = 0; r < pt.rows(); ++r) {
      FitParameter p;
      p.where = pt.where(r);
      auto cell = [&](const char* col) -> std::string {
        const auto c = pt.find_col(col);
        if (!c) return "";
        return trim(pt.cells[r][*c]);
      };
      if (!pt.find_col("name") || !pt.find_col("target"))
        throw InputError(pt.where(), "the parameters table needs columns name and target");
      p.name = cell("name");
      if (p.name.empty()) throw InputError(p.where, "a parameter needs a name");
      if (!names.insert(p.name).second)
        throw InputError(p.where, "parameter '" + p.name + "' given twice");
      const std::string target = cell("target");
      p.lower = pt.number(r, "lower", "-");
      p.upper = pt.number(r, "upper", "-");
      p.initial = pt.find_col("initial") ? pt.number(r, "initial", "-") : 1.0;
      if (!(p.lower > 0 && p.lower < p.upper && p.initial >= p.lower && p.initial <= p.upper))
        throw InputError(p.where, "parameter '" + p.name +
                                      "': need 0 < lower <= initial <= upper, lower < upper");
      const auto colon = target.find(':');
      const auto dot = target.find('.');
      if (colon != std::string::npos) {
        CalibrationParameter c;
        c.name = p.name;
        c.file = target.substr(0, colon);
        c.table = target.substr(colon + 1);
        c.columns = split_ws(cell("columns"));
        c.rows = parse_rows_cell(cell("rows"), p.where);
        c.where = p.where;
        if (c.columns.empty() || c.columns == std::vector<std::string>{"-"})
          throw InputError(p.where, "parameter '" + p.name + "': a table target (" + target +
                                        ") needs the columns to scale");
        if (!files.count(c.file)) {
          std::set<std::string> known;
          for (const auto& [k, v] : files) known.insert(k);
          const std::string hint = io::nearest_name(c.file, known);
          throw InputError(p.where, "parameter '" + p.name + "': '" + c.file +
                                        "' is not ship.xml or a file it references" +
                                        (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
        }
        ShipFiles probe = files;
        apply_factors(probe, {c}, {1.0});  // names a missing table / column
        p.table = c;
      } else if (dot != std::string::npos) {
        p.component = target.substr(0, dot);
        p.coeff = target.substr(dot + 1);
        if (!types.count(p.component)) {
          const std::string hint = io::nearest_name(p.component, types);
          throw InputError(p.where, "parameter '" + p.name + "': the base ship has no component '" +
                                        p.component + "'" +
                                        (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
        }
        ShipFiles probe = files;
        if (scale_coeff(probe.at("ship.xml"), p, 1.0) == 0) {
          std::set<std::string> known;
          for (auto* c : components_of(probe.at("ship.xml"), p.component))
            for (const auto& k : c->coeffs) known.insert(k.name);
          const std::string hint = io::nearest_name(p.coeff, known);
          throw InputError(p.where, "parameter '" + p.name + "': <component type=\"" + p.component +
                                        "\"> has no coeff '" + p.coeff + "'" +
                                        (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
        }
      } else {
        throw InputError(p.where, "parameter '" + p.name + "': target '" + target +
                                      "' must be COMPONENT.COEFF (mmg_hull.Yv) or FILE:TABLE "
                                      "(hull.xml:N_gamma)");
      }
      spec.parameters.push_back(p);
    }
    if (spec.parameters.empty()) throw InputError(pt.where(), "the fit has no parameters");

    const io::XmlTable& rt = x.require_table("records");
    if (!rt.find_col("file")) throw InputError(rt.where(), "the records table needs a column file");
    std::set<std::string> seen;
    for (std::size_t r = 0; r < rt.rows(); ++r) {
      FitRecord rec;
      rec.where = rt.where(r);
      rec.file = resolve(base, trim(rt.cells[r][*rt.find_col("file")]));
      rec.label = fs::path(rec.file).stem().string();
      if (const auto c = rt.find_col("role")) {
        const std::string role = lower(trim(rt.cells[r][*c]));
        if (role != "fit" && role != "holdout")
          throw InputError(rec.where, "role must be fit or holdout (got '" + role + "')");
        rec.holdout = role == "holdout";
      }
      if (!paths::is_file(rec.file))
        throw InputError(rec.where, "record '" + rec.file + "' not found");
      if (!seen.insert(rec.label).second)
        throw InputError(rec.where, "record '" + rec.label + "' listed twice");
      spec.records.push_back(rec);
    }
    int fitted = 0;
    for (const auto& r : spec.records) fitted += r.holdout ? 0 : 1;
    if (fitted == 0) throw InputError(rt.where(), "the fit has no record with role fit");
  });
  io::check_consumed(x);
  return spec;
}

ShipFiles fitted_files(const FitSpec& spec, const ShipFiles& base, const std::vector<double>& f) {
  if (f.size() != spec.parameters.size())
    throw SimulationError("fitted_files: one factor per parameter expected");
  ShipFiles files = base;
  for (std::size_t k = 0; k < f.size(); ++k) {
    const auto& p = spec.parameters[k];
    if (p.table)
      apply_factors(files, {*p.table}, {f[k]});
    else
      scale_coeff(files.at("ship.xml"), p, f[k]);
  }
  return files;
}

// ------------------------------------------------------------------ fit

double fit_cost(const FitSpec& spec, const std::vector<double>& f, int threads) {
  Problem p = make_problem(spec, threads, nullptr);
  std::vector<double> x;
  for (double v : f) x.push_back(std::log(v));
  return cost_at(p, x);
}

FitResult fit(const FitSpec& spec, const FitOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  Problem p = make_problem(spec, opt.threads, opt.progress);
  const std::size_t np = spec.parameters.size();
  FitResult res;
  res.segments = static_cast<int>(p.segments.size());
  res.residuals = static_cast<int>(p.residuals);
  for (const auto& q : spec.parameters) res.initial.push_back(q.initial);
  std::vector<double> x0;
  for (double v : res.initial) x0.push_back(std::log(v));
  std::vector<double> x = x0;
  res.cost_before = cost_at(p, x0);
  if (opt.evaluate_at) {
    if (opt.evaluate_at->size() != np)
      throw InputError("evaluate_at: one factor per parameter expected");
    x.clear();
    for (double v : *opt.evaluate_at) x.push_back(std::log(v));
    res.cost_after = cost_at(p, x);
    res.termination = "evaluated";
  } else {
    const Solved s = solve(p, x0, spec.max_iterations, opt.progress);
    x = s.x;
    res.cost_after = s.cost;
    res.iterations = s.iterations;
    res.termination = s.termination;
  }
  for (double v : x) res.factors.push_back(std::exp(v));
  if (opt.progress)
    *opt.progress << "fit: cost " << res.cost_before << " -> " << res.cost_after << " in "
                  << res.iterations << " iterations (" << res.termination << ")\n";

  // Identifiability: the weighted Jacobian at the optimum (central differences).
  const std::size_t m = p.residuals;
  Eigen::MatrixXd J(m + (spec.prior_weight > 0 ? np : 0), np);
  std::vector<double> r0(m);
  p.residuals_at(x.data(), r0.data());
  {
    J.setZero();
    std::vector<double> xp = x, rp(m), rm(m);
    const double h = spec.step;
    for (std::size_t k = 0; k < np; ++k) {
      xp[k] = x[k] + h;
      p.residuals_at(xp.data(), rp.data());
      xp[k] = x[k] - h;
      p.residuals_at(xp.data(), rm.data());
      xp[k] = x[k];
      for (std::size_t i = 0; i < m; ++i)
        J(static_cast<long>(i), static_cast<long>(k)) = (rp[i] - rm[i]) / (2 * h);
    }
    Eigen::MatrixXd Jd = J.topRows(static_cast<long>(m));
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jd, Eigen::ComputeThinV);
    for (long i = 0; i < svd.singularValues().size(); ++i) {
      res.singular.push_back(svd.singularValues()(i));
      std::vector<double> v;
      for (long k = 0; k < static_cast<long>(np); ++k) v.push_back(svd.matrixV()(k, i));
      res.singular_vectors.push_back(v);
    }
    if (spec.prior_weight > 0)
      for (std::size_t k = 0; k < np; ++k)
        J(static_cast<long>(m + k), static_cast<long>(k)) = std::sqrt(spec.prior_weight);
    const Eigen::MatrixXd C = (J.transpose() * J).completeOrthogonalDecomposition().pseudoInverse();
    res.correlation.assign(np, std::vector<double>(np, 0.0));
    for (std::size_t a = 0; a < np; ++a)
      for (std::size_t b = 0; b < np; ++b)
        res.correlation[a][b] = C(static_cast<long>(a), static_cast<long>(b)) /
                                std::sqrt(C(static_cast<long>(a), static_cast<long>(a)) *
                                          C(static_cast<long>(b), static_cast<long>(b)));
  }

  // Whole-record replays before and after, and leave-one-record-out.
  std::vector<double> f0;
  for (double v : x0) f0.push_back(std::exp(v));
  const auto ship0 = p.ship(f0), ship1 = p.ship(res.factors);
  for (std::size_t k = 0; k < spec.records.size(); ++k) {
    FitRecordResult rr;
    rr.label = spec.records[k].label;
    rr.file = spec.records[k].file;
    rr.holdout = spec.records[k].holdout;
    for (const auto& s : p.segments) rr.segments += s.record == k ? 1 : 0;
    if (opt.replays) {
      rr.before = replay_whole(*ship0, *p.env, p.records[k], spec);
      rr.after = replay_whole(*ship1, *p.env, p.records[k], spec);
    }
    res.records.push_back(rr);
  }
  if (spec.leave_one_out && opt.leave_one_out && !opt.evaluate_at) {
    for (std::size_t k = 0; k < spec.records.size(); ++k) {
      if (spec.records[k].holdout || res.records[k].segments == 0) continue;
      std::vector<double> xk = x;
      if (spec.loo_iterations > 0) {
        p.excluded = {k};
        xk = solve(p, x, spec.loo_iterations).x;
        p.excluded.clear();
      } else {
        // One Gauss-Newton step from the optimum without record k's residuals: H_k dx = -g_k,
        // H_k = J'J - J_k'J_k (prior rows kept), g_k = J'r - J_k'r_k + w x (~ -J_k'r_k at the
        // optimum). Exact for a linear model; the first-order leave-one-out otherwise.
        Eigen::MatrixXd Jk = J;
        Eigen::VectorXd rk = Eigen::VectorXd::Zero(J.rows());
        for (std::size_t i = 0; i < m; ++i) rk(static_cast<long>(i)) = r0[i];
        for (std::size_t kk = 0; kk < np; ++kk)
          if (spec.prior_weight > 0)
            rk(static_cast<long>(m + kk)) = std::sqrt(spec.prior_weight) * x[kk];
        for (std::size_t s2 = 0; s2 < p.segments.size(); ++s2) {
          if (p.segments[s2].record != k) continue;
          const std::size_t n =
              (p.segments[s2].rec.t.size() - 1) * static_cast<std::size_t>(p.per_sample);
          for (std::size_t i = p.offsets[s2]; i < p.offsets[s2] + n; ++i) {
            Jk.row(static_cast<long>(i)).setZero();
            rk(static_cast<long>(i)) = 0;
          }
        }
        const Eigen::VectorXd dx =
            (Jk.transpose() * Jk).completeOrthogonalDecomposition().solve(-(Jk.transpose() * rk));
        for (std::size_t kk = 0; kk < np; ++kk)
          xk[kk] =
              std::clamp(x[kk] + dx(static_cast<long>(kk)), std::log(spec.parameters[kk].lower),
                         std::log(spec.parameters[kk].upper));
      }
      std::vector<double> f;
      for (double v : xk) f.push_back(std::exp(v));
      res.records[k].loo_factors = f;
      res.records[k].loo = replay_whole(*p.ship(f), *p.env, p.records[k], spec);
      if (opt.progress)
        *opt.progress << "leave out " << spec.records[k].label << ": rmse r "
                      << res.records[k].loo->rmse_r_deg_s << " deg/s (fitted "
                      << res.records[k].after.rmse_r_deg_s << ")\n";
    }
  }
  res.evaluations = p.evaluations->load();
  res.wind_note =
      "the base ship has no wind component: the records' measured wind is passed to the replays "
      "(true wind, interpolated) but exerts no force; no windage coefficients are published for "
      "the model, so the fit leaves wind out (its effect is absorbed in the residuals)";
  for (const auto& t : component_types(p.base.at("ship.xml")))
    if (t.find("wind") != std::string::npos)
      res.wind_note = "the base ship's " + t +
                      " component takes the records' measured true wind (interpolated)";
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

// ------------------------------------------------------------------ report

namespace {
nlohmann::json errors_to_json(const ReplayErrors& e) {
  return {{"rmse_u_m_s", e.rmse_u_m_s},
          {"rmse_v_m_s", e.rmse_v_m_s},
          {"rmse_r_deg_s", e.rmse_r_deg_s},
          {"rmse_heading_deg", e.rmse_heading_deg},
          {"max_position_error_m", e.max_position_error_m},
          {"end_position_error_m", e.end_position_error_m},
          {"samples", e.samples}};
}
}  // namespace

nlohmann::json fit_report_json(const FitSpec& spec, const FitResult& r) {
  nlohmann::json j;
  j["spec"] = spec.file;
  j["name"] = spec.name;
  j["base_ship"] = spec.base_ship;
  j["cost_before"] = r.cost_before;
  j["cost_after"] = r.cost_after;
  j["iterations"] = r.iterations;
  j["termination"] = r.termination;
  j["segments"] = r.segments;
  j["residuals"] = r.residuals;
  j["evaluations"] = r.evaluations;
  j["seconds"] = r.seconds;
  j["wind"] = r.wind_note;
  const ShipFiles base = load_ship_files(spec.base_ship);
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    const auto& p = spec.parameters[k];
    nlohmann::json q{
        {"name", p.name},         {"target", p.target()}, {"initial_factor", r.initial[k]},
        {"factor", r.factors[k]}, {"lower", p.lower},     {"upper", p.upper}};
    if (!p.table) {
      for (const auto* c : base.at("ship.xml").sections_named("component"))
        if (c->attribute("type") == p.component)
          if (const auto* k2 = c->find(p.coeff)) {
            const double v = io::parse_real(k2->value, c->where());
            q["base_value"] = v;
            q["value_before"] = v * r.initial[k];
            q["value_after"] = v * r.factors[k];
            break;
          }
    }
    j["parameters"].push_back(q);
  }
  j["identifiability"]["singular_values"] = r.singular;
  j["identifiability"]["right_singular_vectors"] = r.singular_vectors;
  j["identifiability"]["correlation"] = r.correlation;
  for (const auto& rr : r.records) {
    nlohmann::json q{{"record", rr.label},
                     {"file", rr.file},
                     {"role", rr.holdout ? "holdout" : "fit"},
                     {"segments", rr.segments},
                     {"before", errors_to_json(rr.before)},
                     {"after", errors_to_json(rr.after)}};
    if (rr.loo) {
      q["leave_one_out"] = errors_to_json(*rr.loo);
      q["leave_one_out_factors"] = rr.loo_factors;
    }
    j["records"].push_back(q);
  }
  return j;
}

std::string fit_report_markdown(const FitSpec& spec, const FitResult& r) {
  std::ostringstream o;
  const std::size_t np = spec.parameters.size();
  o << "# Fit report: " << spec.name << "\n\n";
  o << "Spec `" << spec.file << "`, base ship `" << spec.base_ship
    << "`. Multiple shooting: " << r.segments << " segments of " << fmt(spec.segment_s)
    << " s (one every " << fmt(spec.segment_every_s) << " s, mean speed >= " << fmt(spec.min_speed)
    << " m/s), " << r.residuals << " residuals (u, v, r" << (spec.fit_heading ? ", heading" : "")
    << " / noise " << fmt(spec.noise_u) << " m/s, " << fmt(spec.noise_v) << " m/s, "
    << fmt(units::to_deg(spec.noise_r)) << " deg/s"
    << (spec.fit_heading ? ", " + fmt(units::to_deg(spec.noise_heading)) + " deg" : "")
    << "). Cost " << fmt(r.cost_before) << " -> " << fmt(r.cost_after) << " in " << r.iterations
    << " iterations (" << r.termination << "), " << r.evaluations << " evaluations, "
    << fmt(r.seconds, "%.0f") << " s.\n\nWind: " << r.wind_note << ".\n\n";
  o << "## Parameters\n\n| name | target | factor before | factor after | bounds "
       "|\n|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < np; ++k)
    o << "| " << spec.parameters[k].name << " | " << spec.parameters[k].target() << " | "
      << fmt(r.initial[k], "%.4f") << " | " << fmt(r.factors[k], "%.4f") << " | "
      << fmt(spec.parameters[k].lower) << " .. " << fmt(spec.parameters[k].upper) << " |\n";
  o << "\n## Identifiability\n\nSingular values of the weighted Jacobian d(residual)/d(ln f) at "
       "the optimum (largest first); for the smallest, the combination of ln f the data cannot "
       "separate (right singular vector, components above 0.2):\n\n| # | singular value | "
       "combination |\n|---|---|---|\n";
  for (std::size_t i = 0; i < r.singular.size(); ++i) {
    std::string comb;
    for (std::size_t k = 0; k < np; ++k)
      if (std::abs(r.singular_vectors[i][k]) > 0.2)
        comb += (comb.empty() ? "" : " ") + fmt(r.singular_vectors[i][k], "%+.2f") + " " +
                spec.parameters[k].name;
    o << "| " << i + 1 << " | " << fmt(r.singular[i], "%.4g") << " | " << comb << " |\n";
  }
  o << "\nCorrelation of ln f (from (J^T J)^-1 with the prior):\n\n|  |";
  for (const auto& p : spec.parameters) o << " " << p.name << " |";
  o << "\n|---|";
  for (std::size_t k = 0; k < np; ++k) o << "---|";
  o << "\n";
  for (std::size_t a = 0; a < np; ++a) {
    o << "| " << spec.parameters[a].name << " |";
    for (std::size_t b = 0; b < np; ++b) o << " " << fmt(r.correlation[a][b], "%+.2f") << " |";
    o << "\n";
  }
  o << "\n## Replay of every record (whole record from its first sample)\n\n"
       "before = base ship, after = fitted ship, LOO = the ship refitted without that record "
       "(its prediction). RMSE u, v [m/s], r [deg/s], heading [deg].\n\n"
       "| record | role | segments | u before | u after | u LOO | v before | v after | v LOO | "
       "r before | r after | r LOO | hdg before | hdg after | hdg LOO |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& rr : r.records) {
    auto loo = [&](double ReplayErrors::*m, const char* f) {
      return rr.loo ? fmt((*rr.loo).*m, f) : std::string("-");
    };
    o << "| " << rr.label << " | " << (rr.holdout ? "holdout" : "fit") << " | " << rr.segments
      << " | " << fmt(rr.before.rmse_u_m_s, "%.3f") << " | " << fmt(rr.after.rmse_u_m_s, "%.3f")
      << " | " << loo(&ReplayErrors::rmse_u_m_s, "%.3f") << " | "
      << fmt(rr.before.rmse_v_m_s, "%.3f") << " | " << fmt(rr.after.rmse_v_m_s, "%.3f") << " | "
      << loo(&ReplayErrors::rmse_v_m_s, "%.3f") << " | " << fmt(rr.before.rmse_r_deg_s, "%.3f")
      << " | " << fmt(rr.after.rmse_r_deg_s, "%.3f") << " | "
      << loo(&ReplayErrors::rmse_r_deg_s, "%.3f") << " | "
      << fmt(rr.before.rmse_heading_deg, "%.1f") << " | " << fmt(rr.after.rmse_heading_deg, "%.1f")
      << " | " << loo(&ReplayErrors::rmse_heading_deg, "%.1f") << " |\n";
  }
  return o.str();
}

void write_fit(const FitSpec& spec, const FitResult& r, const std::string& output_dir) {
  const ShipFiles base = load_ship_files(spec.base_ship);
  ShipFiles files = fitted_files(spec, base, r.factors);
  for (auto& c : files.at("ship.xml").coeffs)
    if (c.name == "provenance") {
      for (const std::string no : {" Not fitted to the records.", "Not fitted to the records."})
        if (const auto at = c.value.find(no); at != std::string::npos) c.value.erase(at, no.size());
      c.value = "Fitted by `ftsim fit " + spec.file + "` (multiple shooting, docs/fit.md) from " +
                spec.base_ship + ": " + c.value;
    }
  std::string header = "GENERATED by `ftsim fit " + spec.file + "` (docs/fit.md): the base ship " +
                       spec.base_ship + " with the fitted factors\n ";
  for (std::size_t k = 0; k < r.factors.size(); ++k)
    header += " " + spec.parameters[k].target() + " x " + fmt(r.factors[k], "%.10g") +
              (k + 1 < r.factors.size() ? ";" : "");
  header += "\n  (fit_report.md and fit_report.json beside this file). Do not edit by hand.";
  write_ship_files(files, output_dir, header);
  io::write_file_atomic((fs::path(output_dir) / "fit_report.json").string(),
                        fit_report_json(spec, r).dump(2) + "\n");
  io::write_file_atomic((fs::path(output_dir) / "fit_report.md").string(),
                        fit_report_markdown(spec, r));
}

}  // namespace ftsim::analysis
