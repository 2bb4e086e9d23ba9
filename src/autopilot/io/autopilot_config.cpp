#include "ftsim/autopilot/io/autopilot_config.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <set>

#include "ftsim/core/text.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/sim/integrator.hpp"

namespace ftsim::autopilot {

namespace {

using text::upper;
/// A code field: must be one of `allowed`, else an InputError naming the field and the codes.
long code_field(const io::XmlSection& f, const std::string& name, long fallback,
                const std::vector<long>& allowed, bool required) {
  if (!f.has(name)) {
    if (required) f.require(name);  // throws "missing required field"
    return fallback;
  }
  const long v = f.integer(name);
  if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    std::string list;
    for (long a : allowed) list += (list.empty() ? "" : ", ") + std::to_string(a);
    throw InputError(f.where(*f.find(name)),
                     "unknown code " + std::to_string(v) + " (expected one of " + list + ")");
  }
  return v;
}

double positive(const io::XmlSection& f, const std::string& name, const std::string& si,
                const std::string& def_unit = "") {
  const double v = f.real(name, si, def_unit);
  if (!(v > 0))
    throw InputError(f.where(*f.find(name)), "must be > 0, found " + f.find(name)->value);
  return v;
}
double non_negative(const io::XmlSection& f, const std::string& name, double fallback,
                    const std::string& si = "-", const std::string& def_unit = "") {
  if (!f.has(name)) return fallback;
  const double v = f.real(name, si, def_unit);
  if (v < 0) throw InputError(f.where(*f.find(name)), "must be >= 0, found " + f.find(name)->value);
  return v;
}

/// Table holding column `col`, or nullptr. The same column in two tables is an error.
const io::XmlTable* table_with(const io::XmlSection& f, const std::string& col) {
  const io::XmlTable* found = nullptr;
  for (const auto& t : f.tables)
    if (t.find_col(col)) {
      if (found)
        throw InputError(t.where(), "column '" + col + "' given in two tables (first at line " +
                                        std::to_string(found->line) + ")");
      found = &t;
    }
  return found;
}

/// Integer count field that must equal the number of rows of the table holding `col`.
void check_count(const io::XmlSection& f, const std::string& count_name, const io::XmlTable* t,
                 const std::string& col, SourceLocation* where) {
  const std::size_t rows = t ? t->rows() : 0;
  if (!f.has(count_name)) {
    if (rows > 0)
      throw InputError(t->where(),
                       "rows of '" + col + "' given but field '" + count_name + "' is missing");
    return;
  }
  const long n = f.integer(count_name);
  if (where) *where = f.where(*f.find(count_name));
  if (n < 0) throw InputError(f.where(*f.find(count_name)), "must be >= 0");
  if (static_cast<std::size_t>(n) != rows)
    throw InputError(f.where(*f.find(count_name)),
                     count_name + " = " + std::to_string(n) + " but " + std::to_string(rows) +
                         " row(s) of '" + col + "' are given" +
                         (t ? " (table at line " + std::to_string(t->line) + ")" : ""));
}

void check_unique_ids(const io::XmlTable& t, const std::vector<int>& ids, const std::string& col) {
  std::set<int> seen;
  for (std::size_t r = 0; r < ids.size(); ++r) {
    if (ids[r] < 1) throw InputError(t.where(r), "column '" + col + "' must be >= 1");
    if (!seen.insert(ids[r]).second)
      throw InputError(t.where(r),
                       "column '" + col + "': number " + std::to_string(ids[r]) + " given twice");
  }
}

void read_thrusters(const io::XmlSection& f, AutopilotConfig& cfg) {
  const io::XmlTable* t = table_with(f, "toeren");
  check_count(f, "AANTAL_THRUSTERS", t, "toeren", &cfg.thrusters_where);
  if (!t) return;
  // The thesis prints only the `toeren` column; its rows are "nr; toeren; type" (10.2.2.2:
  // `<col name="toeren" .../>` then `<row>1; 1.0373 ; 0</row>`). That block is read as printed:
  // a single toeren column whose rows have three cells. Otherwise ftsim takes the number from a
  // column named nr / nr_thruster / nr_schroef (else the row order) and the optional type code
  // from a column named type / soort.
  const bool printed_block = t->cols.size() == 1 && !t->ragged.empty();
  std::optional<std::size_t> nr_col;
  std::optional<std::string> kind_col;
  if (printed_block) {
    t->accept_longer_rows();
    t->find_col("toeren");
  } else {
    for (const char* n : {"nr", "nr_thruster", "nr_schroef", "nr_thr"})
      if (auto c = t->find_col(n)) nr_col = c;
    for (const char* n : {"type", "soort", "thruster_type"})
      if (t->find_col(n)) kind_col = n;
  }
  std::vector<int> ids;
  for (std::size_t r = 0; r < t->rows(); ++r) {
    ThrusterSetting s;
    if (printed_block) {
      const auto& c = t->cells[r];
      SourceLocation w = t->where(r);
      if (c.size() != 3)
        throw InputError(w, "thruster row has " + std::to_string(c.size()) +
                                " cells: the thesis block (one toeren column) needs 3 (nr; "
                                "toeren; type)");
      s.nr = static_cast<int>(io::parse_integer(c[0], w));
      w.element += ", column 'toeren'";
      s.cell = io::parse_real(c[1], w);
      s.where = w;
      s.rps = io::to_si(s.cell, t->cols[0].unit, "1/s", "1/s", w);
      s.kind = static_cast<int>(io::parse_integer(c[2], t->where(r)));
    } else {
      s.nr =
          nr_col ? static_cast<int>(t->integer(r, t->cols[*nr_col].name)) : static_cast<int>(r + 1);
      s.rps = t->number(r, "toeren", "1/s", "1/s");
      s.where = t->where(r);
      s.where.element += ", column 'toeren'";
      s.cell = io::parse_real(t->cells[r][*t->find_col("toeren")], s.where);
      s.kind = kind_col ? static_cast<int>(t->integer(r, *kind_col)) : 0;
    }
    // Type codes (10.2.2.2 lists port, starboard, bow and stern thrusters; the LNG example
    // gives 0 for its two main propellers): 0 main, 1 port, 2 starboard, 3 bow, 4 stern. They are
    // checked against the ship's propeller entries (check_against_ship).
    if (s.kind < 0 || s.kind > 4)
      throw InputError(t->where(r), "thruster type code " + std::to_string(s.kind) +
                                        " (expected 0 main, 1 port, 2 starboard, 3 bow, 4 stern)");
    ids.push_back(s.nr);
    cfg.thrusters.push_back(s);
  }
  check_unique_ids(*t, ids, nr_col ? t->cols[*nr_col].name : "toeren");
}

void read_rudders(const io::XmlSection& f, AutopilotConfig& cfg) {
  const io::XmlTable* t = table_with(f, "roerstand");
  check_count(f, "AANTAL_ROEREN", t, "roerstand", &cfg.rudders_where);
  if (!t) return;
  const bool has_nr = t->find_col("nr_roer").has_value();
  const bool has_status = t->find_col("status").has_value();
  std::vector<int> ids;
  for (std::size_t r = 0; r < t->rows(); ++r) {
    RudderSetting s;
    s.nr = has_nr ? static_cast<int>(t->integer(r, "nr_roer")) : static_cast<int>(r + 1);
    // "roerhoek, positief naar BB": the file is positive to port; internal is starboard helm.
    s.delta = -t->number(r, "roerstand", "rad", "deg");
    if (has_status) {
      const long st = t->integer(r, "status");
      if (st < 0 || st > 2)
        throw InputError(t->where(r), "column 'status': unknown code " + std::to_string(st) +
                                          " (0 defect, 1 half rate, 2 normal)");
      s.status = static_cast<int>(st);
    }
    ids.push_back(s.nr);
    cfg.rudders.push_back(s);
  }
  check_unique_ids(*t, ids, has_nr ? "nr_roer" : "roerstand");
}

void read_speed(const io::XmlSection& f, AutopilotConfig& cfg) {
  auto& sp = cfg.speed;
  const long on = code_field(f, "SpeedControl", 0, {0, 1}, false);
  // ftsim extension: the steering gear's limit flag stops the heading integrators (default on).
  cfg.limit_feedback = code_field(f, "LimitFeedback", 1, {0, 1}, false) == 1;
  sp.enabled = on == 1;
  if (const auto* c = f.find("SpeedControl")) sp.where = f.where(*c);
  if (const io::XmlTable* t = table_with(f, "auto_positie")) {
    if (!t->find_col("auto_snelheid"))
      throw InputError(t->where(), "table with 'auto_positie' has no column 'auto_snelheid'");
    const bool has_nr = t->find_col("nr").has_value();
    // As printed in 10.2.4: the two columns and rows "nr; positie; snelheid" (three cells).
    const bool printed_block = t->cols.size() == 2 && !t->ragged.empty();
    if (printed_block) t->accept_longer_rows();
    for (std::size_t r = 0; r < t->rows(); ++r) {
      if (has_nr && t->integer(r, "nr") != static_cast<long>(r + 1))
        throw InputError(t->where(r), "column 'nr' must number the rows 1, 2, ... in order");
      SpeedPoint p;
      if (printed_block) {
        const auto& c = t->cells[r];
        SourceLocation w = t->where(r);
        if (c.size() != 3)
          throw InputError(w, "speed row has " + std::to_string(c.size()) +
                                  " cells: the thesis block needs 3 (nr; auto_positie; "
                                  "auto_snelheid)");
        if (io::parse_integer(c[0], w) != static_cast<long>(r + 1))
          throw InputError(w, "the row number must number the rows 1, 2, ... in order");
        const auto& cp = t->cols[*t->find_col("auto_positie")];
        const auto& cs = t->cols[*t->find_col("auto_snelheid")];
        const bool pos_first = t->find_col("auto_positie") == 0u;
        p = {io::to_si(io::parse_real(c[pos_first ? 1 : 2], w), cp.unit, "m", "m", w),
             io::to_si(io::parse_real(c[pos_first ? 2 : 1], w), cs.unit, "m/s", "m/s", w)};
      } else {
        p = {t->number(r, "auto_positie", "m", "m"), t->number(r, "auto_snelheid", "m/s", "m/s")};
      }
      if (p.speed < 0) throw InputError(t->where(r), "column 'auto_snelheid' must be >= 0");
      if (!sp.table.empty() && !(p.position > sp.table.back().position))
        throw InputError(t->where(r), "column 'auto_positie' must increase from row to row");
      sp.table.push_back(p);
    }
  } else if (table_with(f, "auto_snelheid")) {
    throw InputError(table_with(f, "auto_snelheid")->where(),
                     "table with 'auto_snelheid' has no column 'auto_positie'");
  }
  if (!sp.enabled) {
    // Known fields of a switched-off speed controller: accepted, they have no effect.
    for (const char* n :
         {"Psnelheid", "Isnelheid", "Zelfpropulsie", "Vtrigger", "Nlimiter", "Nlimiterlow"})
      f.accept(n);
    return;
  }
  // With the speed controller on, its fields are required (thesis 10.2.4).
  if (sp.table.empty())
    throw InputError(f.where(*f.find("SpeedControl")),
                     "SpeedControl = 1 needs the auto_positie / auto_snelheid table");
  sp.kp = non_negative(f, "Psnelheid", 0, "-");
  f.require("Psnelheid");
  sp.ki = non_negative(f, "Isnelheid", 0, "-");
  f.require("Isnelheid");
  sp.alpha = positive(f, "Zelfpropulsie", "-");
  sp.trigger = non_negative(f, "Vtrigger", 0, "m/s", "m/s");
  f.require("Vtrigger");
  sp.limiter_high = positive(f, "Nlimiter", "-");
  sp.limiter_low = non_negative(f, "Nlimiterlow", 0, "-");
  f.require("Nlimiterlow");
  if (!(sp.limiter_low <= 1.0 && sp.limiter_high >= 1.0 && sp.limiter_low < sp.limiter_high))
    throw InputError(f.where(*f.find("Nlimiter")),
                     "need Nlimiterlow <= 1 <= Nlimiter and Nlimiterlow < Nlimiter");
}

void read_controller(const io::XmlSection& f, AutopilotConfig& cfg) {
  // Controller and filter codes: required for the pilots that steer by a heading controller.
  const bool needs = cfg.type_auto == "COURSECONTROL" || cfg.type_auto == "TRACKCONTROL";
  cfg.controller =
      static_cast<ControllerCode>(code_field(f, "ControllerType", 0, {0, 10, 20, 30, 40}, needs));
  cfg.strategy =
      static_cast<FilterCode>(code_field(f, "Strategy", 0, {0, 10, 11, 12, 20, 21, 22}, false));
  if (cfg.strategy != FilterCode::None)
    cfg.tuning_parameter = positive(f, "TuningParameter", "-");
  else
    cfg.tuning_parameter = f.real_or("TuningParameter", 1.0);

  const auto c = cfg.controller;
  if (c == ControllerCode::Pid || c == ControllerCode::AdaptivePid ||
      c == ControllerCode::FuzzyPid) {
    if (needs || f.has("COURSECONTROL_P")) {
      cfg.kp = non_negative(f, "COURSECONTROL_P", 0, "-");
      f.require("COURSECONTROL_P");
      cfg.ki = non_negative(f, "COURSECONTROL_I", 0, "1/s", "1/s");
      f.require("COURSECONTROL_I");
      cfg.kd = non_negative(f, "COURSECONTROL_D", 0, "s", "s");
      f.require("COURSECONTROL_D");
    }
  }
  cfg.adaptive_min_rps = non_negative(f, "AdaptiveMinRps", 0, "1/s", "1/s");
  if (c == ControllerCode::Fuzzy || c == ControllerCode::FuzzyPid) {
    cfg.fuzzy.membership =
        static_cast<Membership>(code_field(f, "FuzzyMembership", 1, {1, 2, 3}, true));
    cfg.fuzzy.max_main_error = positive(f, "MaxMainError", "rad", "rad");
    cfg.fuzzy.max_derived_error = positive(f, "MaxDerivedError", "rad/s", "rad/s");
  }
  if (c == ControllerCode::FuzzyPid) {
    cfg.fuzzy.max_p_variation = positive(f, "MaxPvariation", "-");
    cfg.fuzzy.max_i_variation = positive(f, "MaxIvariation", "1/s", "1/s");
    cfg.fuzzy.max_d_variation = positive(f, "MaxDvariation", "s", "s");
  }
  if (c == ControllerCode::Backstepping) {
    cfg.backstepping.K = positive(f, "NomotoK", "1/s", "1/s");
    cfg.backstepping.T = positive(f, "NomotoT", "s", "s");
    cfg.backstepping.alpha = non_negative(f, "NomotoAlpha", 0.0, "-");
    cfg.backstepping.k1 = positive(f, "BacksteppingK1", "1/s", "1/s");
    cfg.backstepping.k2 = positive(f, "BacksteppingK2", "1/s", "1/s");
    cfg.backstepping.omega =
        f.has("BacksteppingOmega") ? positive(f, "BacksteppingOmega", "1/s", "1/s") : 1.0;
  }
}

/// One of `names` (case-insensitive), else an InputError listing them.
std::string choice(const io::XmlSection& f, const std::string& field, const std::string& fallback,
                   const std::vector<std::string>& names) {
  if (!f.has(field)) return fallback;
  const std::string v = text::lower(f.string(field));
  for (const auto& n : names)
    if (v == n) return v;
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw InputError(f.where(*f.find(field)),
                   "unknown value '" + f.find(field)->value + "' (expected one of " + list + ")");
}

void read_pmtc(const io::XmlSection& f, AutopilotConfig& cfg) {
  auto& p = cfg.pmtc;
  // Table 7.8: the three weight settings (c_F, c_M, c_A).
  static const double kSettings[3][3] = {{1.0, 0.5, 0.0}, {1.0, 1.0, 0.5}, {0.0, 1.0, 0.0}};
  const bool weights = f.has("PMTC_cF") || f.has("PMTC_cM") || f.has("PMTC_cA");
  p.setting = static_cast<int>(code_field(f, "PMTC_Setting", 0, {1, 2, 3}, false));
  if (p.setting == 0 && !weights)
    throw InputError(cfg.type_where,
                     "VOLG_BAAN needs PMTC_Setting (1, 2, 3: thesis Table 7.8) or the weights "
                     "PMTC_cF, PMTC_cM, PMTC_cA");
  if (p.setting > 0) {
    p.c_fore = kSettings[p.setting - 1][0];
    p.c_mid = kSettings[p.setting - 1][1];
    p.c_aft = kSettings[p.setting - 1][2];
  }
  p.c_fore = non_negative(f, "PMTC_cF", p.c_fore);
  p.c_mid = non_negative(f, "PMTC_cM", p.c_mid);
  p.c_aft = non_negative(f, "PMTC_cA", p.c_aft);
  if (p.c_fore + p.c_mid + p.c_aft <= 0)
    throw InputError(f.where(), "PMTC_cF + PMTC_cM + PMTC_cA must be > 0");
  if (f.has("PMTC_Horizon") && f.has("PMTC_LookAhead"))
    throw InputError(
        f.where(*f.find("PMTC_LookAhead")),
        "give either PMTC_Horizon (fixed dt) or PMTC_LookAhead (dt = xi / u), not both");
  if (f.has("PMTC_Horizon")) p.horizon = positive(f, "PMTC_Horizon", "s", "s");
  if (f.has("PMTC_LookAhead")) p.look_ahead = positive(f, "PMTC_LookAhead", "m", "m");
  if (f.has("PMTC_RudderStep")) p.rudder_step = positive(f, "PMTC_RudderStep", "rad", "deg");
  if (f.has("PMTC_RudderPeriod")) p.rudder_period = positive(f, "PMTC_RudderPeriod", "s", "s");
  if (f.has("PMTC_PropellerPeriod"))
    p.propeller_period = positive(f, "PMTC_PropellerPeriod", "s", "s");
  p.propeller_search = code_field(f, "PMTC_Propeller", 1, {0, 1}, false) == 1;
  if (const io::XmlTable* t = table_with(f, "telegraaf_toeren")) {
    p.telegraph = t->column("telegraaf_toeren", "1/s", "1/s");
    for (std::size_t r = 0; r < p.telegraph.size(); ++r)
      if (!(p.telegraph[r] > 0)) throw InputError(t->where(r), "telegraaf_toeren must be > 0");
  }
  p.speed_weight = non_negative(f, "PMTC_SpeedWeight", 0.0);  // s^2 (SI, no unit)
  p.integrated_cost = code_field(f, "PMTC_IntegratedCost", 0, {0, 1}, false) == 1;
  if (f.has("PMTC_PredictionStep"))
    p.prediction_step = positive(f, "PMTC_PredictionStep", "s", "s");
  p.prediction_integrator = choice(f, "PMTC_PredictionIntegrator", "rk4", integrator_names());
  p.prediction_full_6dof =
      choice(f, "PMTC_PredictionModel", "horizontal", {"horizontal", "full"}) == "full";
  p.exhaustive = choice(f, "PMTC_Search", "pruned", {"pruned", "exhaustive"}) == "exhaustive";
  if (p.speed_weight > 0 && cfg.speed.table.empty())
    throw InputError(f.where(*f.find("PMTC_SpeedWeight")),
                     "PMTC_SpeedWeight needs the auto_positie / auto_snelheid speed table");
}

}  // namespace

std::optional<double> AutopilotConfig::duration() const {
  if (is_track_type() || !vaarlengte) return std::nullopt;
  return *vaarlengte * 0.1;  // "Lengte van de vaart in tijdstappen van 0.1s"
}

AutopilotConfig read_autopilot_config(const io::XmlSection& f, const std::string& base_dir) {
  AutopilotConfig cfg;
  cfg.file = f.file;
  const auto& ta = f.require("type_auto");
  cfg.type_auto = upper(ta.value);
  cfg.type_where = f.where(ta);

  if (cfg.type_auto == "COURSECONTROL") {
    cfg.heading = f.real("Heading", "rad", "deg");
  } else if (f.has("Heading")) {
    cfg.heading = f.real("Heading", "rad", "deg");
  }
  if (cfg.is_track_type()) {
    cfg.vaarlengte = positive(f, "vaarlengte", "-");
  } else if (f.has("vaarlengte")) {
    cfg.vaarlengte = positive(f, "vaarlengte", "-");
  }

  read_thrusters(f, cfg);
  read_rudders(f, cfg);

  cfg.c_look_ahead = f.has("cLookAhead") ? positive(f, "cLookAhead", "-") : 1.5;
  cfg.waypoint_select = f.has("WaypointSelect") ? positive(f, "WaypointSelect", "-") : 0.5;
  if (f.has("RunFreq")) {
    cfg.run_frequency = positive(f, "RunFreq", "1/s", "1/s");
    cfg.run_frequency_where = f.where(*f.find("RunFreq"));
    cfg.run_frequency_written = f.find("RunFreq")->value;
  }

  read_controller(f, cfg);
  read_speed(f, cfg);
  if (cfg.type_auto == "VOLG_BAAN") read_pmtc(f, cfg);

  // Track reference (ftsim): <coeff name="track" type="string" value="../../tracks/x.xml"/>.
  // In the FHR input list the track is the ALG entry; a scenario may give it there instead.
  if (const auto* t = f.find("track")) {
    cfg.track_where = f.where(*t);
    if (t->value.empty()) throw InputError(cfg.track_where, "empty track path");
    cfg.track_written = t->value;
    std::filesystem::path p(t->value);
    std::string dir = base_dir;
    if (dir.empty() && !f.file.empty() && f.file.front() != '<')
      dir = std::filesystem::path(f.file).parent_path().string();
    if (p.is_relative() && !dir.empty()) p = std::filesystem::path(dir) / p;
    cfg.track_file = p.lexically_normal().string();
  }
  return cfg;
}

namespace {

using Field = SpecField<AutopilotConfig>;
using Setter = std::function<void(AutopilotConfig&, double)>;

void must_be_positive(double v, const std::string& written, const SourceLocation& w) {
  if (!(v > 0)) throw InputError(w, "must be > 0, found " + written);
}
void must_be_non_negative(double v, const std::string& written, const SourceLocation& w) {
  if (v < 0) throw InputError(w, "must be >= 0, found " + written);
}
long must_be_code(double v, const std::vector<long>& allowed, const SourceLocation& w) {
  const long c = std::lround(v);
  if (static_cast<double>(c) != v ||
      std::find(allowed.begin(), allowed.end(), c) == allowed.end()) {
    std::string list;
    for (long a : allowed) list += (list.empty() ? "" : ", ") + std::to_string(a);
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    throw InputError(w, "unknown code " + std::string(buf) + " (expected one of " + list + ")");
  }
  return c;
}

Field positive_field(std::string name, std::string si, std::string unit, Setter set) {
  return {{std::move(name)},
          std::move(si),
          std::move(unit),
          [set](AutopilotConfig& c, double v, const std::string& w, const SourceLocation& at) {
            must_be_positive(v, w, at);
            set(c, v);
          }};
}
Field non_negative_field(std::string name, std::string si, std::string unit, Setter set) {
  return {{std::move(name)},
          std::move(si),
          std::move(unit),
          [set](AutopilotConfig& c, double v, const std::string& w, const SourceLocation& at) {
            must_be_non_negative(v, w, at);
            set(c, v);
          }};
}
Field code_field(std::string name, std::vector<long> allowed,
                 std::function<void(AutopilotConfig&, long)> set) {
  return {{std::move(name)},
          "-",
          "",
          [allowed, set](AutopilotConfig& c, double v, const std::string&,
                         const SourceLocation& at) { set(c, must_be_code(v, allowed, at)); }};
}

}  // namespace

const SpecFields<AutopilotConfig>& autopilot_fields() {
  // The names and rules of read_autopilot_config (keep the two in step: test
  // AutopilotFields.EditEqualsReadingTheEditedFile reads each field both ways).
  static const SpecFields<AutopilotConfig> table({
      {{"Heading"},
       "rad",
       "deg",
       [](AutopilotConfig& c, double v, const std::string&, const SourceLocation&) {
         c.heading = v;
       }},
      positive_field("vaarlengte", "-", "", [](AutopilotConfig& c, double v) { c.vaarlengte = v; }),
      positive_field("cLookAhead", "-", "",
                     [](AutopilotConfig& c, double v) { c.c_look_ahead = v; }),
      positive_field("WaypointSelect", "-", "",
                     [](AutopilotConfig& c, double v) { c.waypoint_select = v; }),
      {{"RunFreq"},
       "1/s",
       "1/s",
       [](AutopilotConfig& c, double v, const std::string& w, const SourceLocation& at) {
         must_be_positive(v, w, at);
         c.run_frequency = v;
         c.run_frequency_written = w;
         if (c.run_frequency_where.file.empty()) c.run_frequency_where = at;
       }},
      code_field("ControllerType", {0, 10, 20, 30, 40},
                 [](AutopilotConfig& c, long v) { c.controller = static_cast<ControllerCode>(v); }),
      code_field("Strategy", {0, 10, 11, 12, 20, 21, 22},
                 [](AutopilotConfig& c, long v) { c.strategy = static_cast<FilterCode>(v); }),
      {{"TuningParameter"},
       "-",
       "",
       [](AutopilotConfig& c, double v, const std::string& w, const SourceLocation& at) {
         if (c.strategy != FilterCode::None) must_be_positive(v, w, at);
         c.tuning_parameter = v;
       }},
      non_negative_field("COURSECONTROL_P", "-", "",
                         [](AutopilotConfig& c, double v) { c.kp = v; }),
      non_negative_field("COURSECONTROL_I", "1/s", "1/s",
                         [](AutopilotConfig& c, double v) { c.ki = v; }),
      non_negative_field("COURSECONTROL_D", "s", "s",
                         [](AutopilotConfig& c, double v) { c.kd = v; }),
      non_negative_field("AdaptiveMinRps", "1/s", "1/s",
                         [](AutopilotConfig& c, double v) { c.adaptive_min_rps = v; }),
      code_field(
          "FuzzyMembership", {1, 2, 3},
          [](AutopilotConfig& c, long v) { c.fuzzy.membership = static_cast<Membership>(v); }),
      positive_field("MaxMainError", "rad", "rad",
                     [](AutopilotConfig& c, double v) { c.fuzzy.max_main_error = v; }),
      positive_field("MaxDerivedError", "rad/s", "rad/s",
                     [](AutopilotConfig& c, double v) { c.fuzzy.max_derived_error = v; }),
      positive_field("MaxPvariation", "-", "",
                     [](AutopilotConfig& c, double v) { c.fuzzy.max_p_variation = v; }),
      positive_field("MaxIvariation", "1/s", "1/s",
                     [](AutopilotConfig& c, double v) { c.fuzzy.max_i_variation = v; }),
      positive_field("MaxDvariation", "s", "s",
                     [](AutopilotConfig& c, double v) { c.fuzzy.max_d_variation = v; }),
      positive_field("NomotoK", "1/s", "1/s",
                     [](AutopilotConfig& c, double v) { c.backstepping.K = v; }),
      positive_field("NomotoT", "s", "s",
                     [](AutopilotConfig& c, double v) { c.backstepping.T = v; }),
      non_negative_field("NomotoAlpha", "-", "",
                         [](AutopilotConfig& c, double v) { c.backstepping.alpha = v; }),
      positive_field("BacksteppingK1", "1/s", "1/s",
                     [](AutopilotConfig& c, double v) { c.backstepping.k1 = v; }),
      positive_field("BacksteppingK2", "1/s", "1/s",
                     [](AutopilotConfig& c, double v) { c.backstepping.k2 = v; }),
      positive_field("BacksteppingOmega", "1/s", "1/s",
                     [](AutopilotConfig& c, double v) { c.backstepping.omega = v; }),
      non_negative_field("Psnelheid", "-", "",
                         [](AutopilotConfig& c, double v) { c.speed.kp = v; }),
      non_negative_field("Isnelheid", "-", "",
                         [](AutopilotConfig& c, double v) { c.speed.ki = v; }),
      positive_field("Zelfpropulsie", "-", "",
                     [](AutopilotConfig& c, double v) { c.speed.alpha = v; }),
      non_negative_field("Vtrigger", "m/s", "m/s",
                         [](AutopilotConfig& c, double v) { c.speed.trigger = v; }),
      positive_field("Nlimiter", "-", "",
                     [](AutopilotConfig& c, double v) { c.speed.limiter_high = v; }),
      non_negative_field("Nlimiterlow", "-", "",
                         [](AutopilotConfig& c, double v) { c.speed.limiter_low = v; }),
      code_field("PMTC_Setting", {1, 2, 3},
                 [](AutopilotConfig& c, long v) {
                   static const double kW[3][3] = {
                       {1.0, 0.5, 0.0}, {1.0, 1.0, 0.5}, {0.0, 1.0, 0.0}};  // Table 7.8
                   c.pmtc.setting = static_cast<int>(v);
                   c.pmtc.c_fore = kW[v - 1][0];
                   c.pmtc.c_mid = kW[v - 1][1];
                   c.pmtc.c_aft = kW[v - 1][2];
                 }),
      non_negative_field("PMTC_cF", "-", "",
                         [](AutopilotConfig& c, double v) { c.pmtc.c_fore = v; }),
      non_negative_field("PMTC_cM", "-", "",
                         [](AutopilotConfig& c, double v) { c.pmtc.c_mid = v; }),
      non_negative_field("PMTC_cA", "-", "",
                         [](AutopilotConfig& c, double v) { c.pmtc.c_aft = v; }),
      positive_field("PMTC_Horizon", "s", "s",
                     [](AutopilotConfig& c, double v) {
                       c.pmtc.horizon = v;
                       c.pmtc.look_ahead = 0;
                     }),
      positive_field("PMTC_LookAhead", "m", "m",
                     [](AutopilotConfig& c, double v) { c.pmtc.look_ahead = v; }),
      positive_field("PMTC_RudderStep", "rad", "deg",
                     [](AutopilotConfig& c, double v) { c.pmtc.rudder_step = v; }),
      positive_field("PMTC_RudderPeriod", "s", "s",
                     [](AutopilotConfig& c, double v) { c.pmtc.rudder_period = v; }),
      positive_field("PMTC_PropellerPeriod", "s", "s",
                     [](AutopilotConfig& c, double v) { c.pmtc.propeller_period = v; }),
      code_field("PMTC_Propeller", {0, 1},
                 [](AutopilotConfig& c, long v) { c.pmtc.propeller_search = v == 1; }),
      non_negative_field("PMTC_SpeedWeight", "-", "",
                         [](AutopilotConfig& c, double v) { c.pmtc.speed_weight = v; }),
      code_field("PMTC_IntegratedCost", {0, 1},
                 [](AutopilotConfig& c, long v) { c.pmtc.integrated_cost = v == 1; }),
      positive_field("PMTC_PredictionStep", "s", "s",
                     [](AutopilotConfig& c, double v) { c.pmtc.prediction_step = v; }),
  });
  return table;
}

void check_config(const AutopilotConfig& cfg, const SourceLocation& where) {
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) throw InputError(where, what);
  };
  const auto c = cfg.controller;
  const std::string code = "ControllerType " + std::to_string(static_cast<int>(c));
  if (cfg.strategy != FilterCode::None)
    need(cfg.tuning_parameter > 0, "Strategy " + std::to_string(static_cast<int>(cfg.strategy)) +
                                       " needs TuningParameter > 0");
  if (c == ControllerCode::Fuzzy || c == ControllerCode::FuzzyPid)
    need(cfg.fuzzy.max_main_error > 0 && cfg.fuzzy.max_derived_error > 0,
         code + " needs MaxMainError and MaxDerivedError > 0");
  if (c == ControllerCode::FuzzyPid)
    need(cfg.fuzzy.max_p_variation > 0 && cfg.fuzzy.max_i_variation > 0 &&
             cfg.fuzzy.max_d_variation > 0,
         code + " needs MaxPvariation, MaxIvariation and MaxDvariation > 0");
  if (c == ControllerCode::Backstepping)
    need(cfg.backstepping.K > 0 && cfg.backstepping.T > 0 && cfg.backstepping.k1 > 0 &&
             cfg.backstepping.k2 > 0,
         code + " needs NomotoK, NomotoT, BacksteppingK1 and BacksteppingK2 > 0");
  if (cfg.speed.enabled)
    need(cfg.speed.limiter_low <= 1.0 && cfg.speed.limiter_high >= 1.0 &&
             cfg.speed.limiter_low < cfg.speed.limiter_high,
         "need Nlimiterlow <= 1 <= Nlimiter and Nlimiterlow < Nlimiter");
  if (cfg.type_auto == "VOLG_BAAN") {
    need(cfg.pmtc.c_fore + cfg.pmtc.c_mid + cfg.pmtc.c_aft > 0,
         "PMTC_cF + PMTC_cM + PMTC_cA must be > 0");
    need(!(cfg.pmtc.speed_weight > 0 && cfg.speed.table.empty()),
         "PMTC_SpeedWeight needs the auto_positie / auto_snelheid speed table");
  }
}

AutopilotConfig with_field(const AutopilotConfig& cfg, const std::string& name, double value,
                           const std::string& unit) {
  AutopilotConfig c = cfg;
  const SourceLocation where{cfg.type_where.file, 0, "edited field '" + name + "'"};
  autopilot_fields().set(c, cfg.type_auto, name, value, unit, where);
  check_config(c, where);
  return c;
}

void check_against_ship(const AutopilotConfig& cfg, const ShipModel& ship) {
  if (!cfg.thrusters.empty() && cfg.thrusters.size() != ship.propellers.size())
    throw InputError(cfg.thrusters_where,
                     std::to_string(cfg.thrusters.size()) + " thruster row(s) but the ship '" +
                         ship.particulars.name + "' has " + std::to_string(ship.propellers.size()) +
                         " propeller(s)");
  if (!cfg.rudders.empty() && cfg.rudders.size() != ship.rudders.size())
    throw InputError(cfg.rudders_where, std::to_string(cfg.rudders.size()) +
                                            " rudder row(s) but the ship '" +
                                            ship.particulars.name + "' has " +
                                            std::to_string(ship.rudders.size()) + " rudder(s)");
  for (const auto& t : cfg.thrusters)
    if (t.nr < 1 || static_cast<std::size_t>(t.nr) > ship.propellers.size())
      throw InputError(cfg.thrusters_where,
                       "thruster number " + std::to_string(t.nr) + " does not exist on the ship");
  for (const auto& r : cfg.rudders) {
    if (r.nr < 1 || static_cast<std::size_t>(r.nr) > ship.rudders.size())
      throw InputError(cfg.rudders_where,
                       "rudder number " + std::to_string(r.nr) + " does not exist on the ship");
    const double max = ship.rudders[static_cast<std::size_t>(r.nr - 1)].max_angle;
    if (max > 0 && std::abs(r.delta) > max + 1e-12)
      throw InputError(cfg.rudders_where, "rudder " + std::to_string(r.nr) + " angle " +
                                              std::to_string(units::to_deg(-r.delta)) +
                                              " deg exceeds the ship's " +
                                              std::to_string(units::to_deg(max)) + " deg");
  }
  for (const auto& t : cfg.thrusters) {
    const PropellerSpec& p = ship.propellers[static_cast<std::size_t>(t.nr - 1)];
    const bool ok = t.kind == 3   ? p.kind == PropellerKind::Bow
                    : t.kind == 4 ? p.kind == PropellerKind::Stern
                    : t.kind == 1 ? p.is_main() && p.y < 0
                    : t.kind == 2 ? p.is_main() && p.y > 0
                                  : p.is_main();
    if (!ok) {
      const char* what = p.kind == PropellerKind::Bow     ? "a bow thruster (code 3)"
                         : p.kind == PropellerKind::Stern ? "a stern thruster (code 4)"
                         : p.y < 0                        ? "a main propeller to port (code 0 or 1)"
                         : p.y > 0 ? "a main propeller to starboard (code 0 or 2)"
                                   : "a centreline main propeller (code 0)";
      throw InputError(cfg.thrusters_where, "thruster " + std::to_string(t.nr) + " has type code " +
                                                std::to_string(t.kind) +
                                                " but the ship's propeller " +
                                                std::to_string(t.nr) + " is " + what);
    }
  }
  for (const auto& t : cfg.thrusters) {
    if (ship.propellers[static_cast<std::size_t>(t.nr - 1)].is_cpp()) continue;  // a position
    const double max = ship.propellers[static_cast<std::size_t>(t.nr - 1)].max_rps;
    if (max > 0 && std::abs(t.rps) > max)
      throw InputError(cfg.thrusters_where,
                       "thruster " + std::to_string(t.nr) + " rate " + std::to_string(t.rps) +
                           " rps exceeds the ship's max " + std::to_string(max));
  }
}

ThrusterOrders thruster_orders(const AutopilotConfig& cfg, const ShipModel& ship) {
  ThrusterOrders o;
  if (cfg.thrusters.empty()) return o;
  o.rps.assign(ship.propellers.size(), 0.0);
  if (ship.has_cpp()) o.pitch = ship.design_pitch();
  for (const auto& t : cfg.thrusters) {
    const std::size_t i = static_cast<std::size_t>(t.nr - 1);
    const PropellerSpec& p = ship.propellers.at(i);
    if (p.is_cpp()) {
      // thesis 10.2.2.2: "telegraafpositie bij CPP-propellers"
      o.pitch[i] = ship.telegraph_pitch_ratio(t.cell, t.where);
      o.rps[i] = p.shaft_rps;
    } else {
      o.rps[i] = t.rps;
    }
  }
  return o;
}

}  // namespace ftsim::autopilot
