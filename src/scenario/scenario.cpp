#include "ftsim/scenario/scenario.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "ftsim/autopilot/io/track.hpp"
#include "ftsim/core/datetime.hpp"
#include "ftsim/core/path_checks.hpp"
#include "ftsim/core/text.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/environment/confined_environment.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/io/csv.hpp"
#include "ftsim/manoeuvres/imo_criteria.hpp"
#include "ftsim/manoeuvres/kpi_registry.hpp"
#include "ftsim/manoeuvres/manoeuvre_spec.hpp"
#include "ftsim/model/ship_loader.hpp"
#include "ftsim/record/csv_sink.hpp"
#include "ftsim/record/output_folder.hpp"
#include "ftsim/scenario/scenario_reader.hpp"
#include "ftsim/sim/integrator.hpp"
#include "ftsim/sim/pilot_registry.hpp"

namespace ftsim {

namespace fs = std::filesystem;

namespace {

using text::lower;
using text::resolve;
constexpr double kMaxAngleDeg = 1e6;      // larger "angles" are unit or typing errors
constexpr double kMaxCoordinate = 1.0e7;  // m: no waterway is 10,000 km from its origin

/// Read a Table 10.1 input list; its FHR-format entries that ftsim does not read are errors.
autopilot::InputList read_checked_list(const std::string& lp) {
  autopilot::InputList list = autopilot::read_input_list(lp);
  const std::pair<const char*, const std::optional<autopilot::InputList::Entry>*> unread[] = {
      {"LDC", &list.ldc}, {"BEW", &list.bew}, {"RMP", &list.rmp},
      {"CNT", &list.cnt}, {"BOD", &list.bod}, {"SNE", &list.sne},
      {"INI", &list.ini}, {"KAN", &list.kan}, {"OEV", &list.oev}};
  for (const auto& [tag, e] : unread)
    if (*e)
      throw InputError({lp, (*e)->line, std::string("tag ") + tag},
                       std::string("input-list entry ") + tag +
                           " is an FHR-format file that ftsim run does not read: give that "
                           "input in the scenario (ship, <environment>) and drop the line");
  return list;
}

/// The EQP entry as the run's ship: it must be an ftsim ship (folder with ship.xml or a <ship>
/// file).
std::string list_ship(const autopilot::InputList& list) {
  const std::string ship = list.eqp->path;
  const bool folder = paths::is_file(fs::path(ship) / "ship.xml");
  if (!folder && !(paths::is_file(ship) && io::load_xml(ship).tag == "ship"))
    throw InputError({list.file, list.eqp->line, "tag EQP"},
                     "EQP '" + ship +
                         "' is not an ftsim ship (a folder with ship.xml or a <ship> file); "
                         "give the scenario's 'ship' instead");
  return ship;
}

/// The list's untagged autopilot line as the run's autopilot file.
void load_list_autopilot(Scenario& s, const autopilot::InputList& list) {
  s.autopilot_file = list.autopilot->path;
  if (!paths::is_file(s.autopilot_file))
    throw InputError({list.file, list.autopilot->line, "autopilot path"},
                     "autopilot file '" + s.autopilot_file + "' does not exist");
  s.autopilot = io::load_xml(s.autopilot_file);
  io::expect_root(s.autopilot, {"autopilot"});
}

/// The track of a TRACKCONTROL / VOLG_BAAN run: the ALG entry (an absolute path), unless the
/// autopilot file names one itself (both: an error).
void add_list_track(Scenario& s, const autopilot::InputList& list) {
  if (!list.alg) return;
  if (const auto* t = s.autopilot.find("track"))
    throw InputError(s.autopilot.where(*t),
                     "the track is given both here and as ALG in the input list " + list.file);
  io::XmlCoeff c;
  c.name = "track";
  c.type = "string";
  c.value = fs::absolute(list.alg->path).lexically_normal().string();
  c.line = list.alg->line;
  s.autopilot.coeffs.push_back(c);
}

}  // namespace

bool is_input_list(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  char c = 0;
  int n = 0;
  // (a UTF-8 byte-order mark before the '<' of an XML file)
  while (in.get(c)) {
    const auto u = static_cast<unsigned char>(c);
    if (n < 3 && (u == 0xEF || u == 0xBB || u == 0xBF)) {
      ++n;
      continue;
    }
    if (!std::isspace(u)) return c != '<';
  }
  return false;  // empty: the scenario reader names it
}

Scenario scenario_from_input_list(const std::string& path, const InputListRun& run) {
  if (!paths::is_file(path)) throw InputError({path, 0, ""}, "input list not found");
  Scenario s;
  s.file = path;
  s.base_dir = fs::path(path).parent_path().string();
  if (s.base_dir.empty()) s.base_dir = ".";
  s.name = fs::path(path).stem().string();
  const autopilot::InputList list = read_checked_list(path);
  if (!list.eqp)
    throw InputError({path, 0, "EQP"},
                     "the input list names no ship: add an EQP line (EQP,<ftsim ship folder or "
                     "ship.xml>; thesis Table 10.1)");
  s.ship = list_ship(list);
  if (!list.autopilot)
    throw InputError({path, 0, "autopilot path"},
                     "the input list has no autopilot line: add the autopilot file's path as an "
                     "untagged line (thesis Table 10.1)");
  load_list_autopilot(s, list);
  add_list_track(s, list);
  const auto& ta = s.autopilot.require("type_auto");
  const std::string type = text::upper(ta.value);
  if ((type == "TRACKCONTROL" || type == "VOLG_BAAN") && !list.alg && !s.autopilot.find("track"))
    throw InputError({path, list.autopilot->line, "autopilot path"},
                     type +
                         " needs a track: add an ALG line (ALG,<track file>) to the input "
                         "list, or a 'track' field to the autopilot file " +
                         s.autopilot_file);
  s.environment = run.environment;
  if (s.environment.where.file.empty()) s.environment.where = {path, 0, ""};
  s.speed = run.speed;
  if (!std::isfinite(s.speed) || !(s.speed >= 0))
    throw InputError({path, 0, ""}, "the approach speed must be a finite number >= 0");
  s.duration = run.duration;
  return s;
}

Scenario load_scenario(const std::string& path) {
  if (!paths::is_file(path)) throw InputError({path, 0, ""}, "scenario file not found");
  std::string base_dir = fs::path(path).parent_path().string();
  if (base_dir.empty()) base_dir = ".";
  return read_scenario(io::load_xml(path), path, base_dir);
}

Scenario parse_scenario(const std::string& xml, const std::string& name,
                        const std::string& base_dir) {
  return read_scenario(io::parse_xml(xml, name), "", base_dir.empty() ? "." : base_dir);
}

Scenario read_scenario(const io::XmlSection& x, const std::string& path,
                       const std::string& base_dir) {
  io::expect_root(x, {"scenario"});
  return io::reading(x, [&] {
    Scenario s;
    s.file = path;
    s.base_dir = base_dir;
    x.find("description");  // free text, accepted

    const auto name_attr = x.attribute("name");
    if (name_attr && x.has("name"))
      throw InputError(x.where(*x.find("name")), "name given both as attribute and as a field");
    s.name = name_attr ? *name_attr
                       : x.string_or("name", path.empty() ? std::string("scenario")
                                                          : fs::path(path).stem().string());
    // The FHR input list of thesis Table 10.1 (docs/scenario.md): its untagged line is the
    // autopilot file, ALG the track, EQP the ship when it is an ftsim ship (folder with ship.xml
    // or a <ship> file). The FHR-format entries ftsim does not read are errors.
    std::optional<autopilot::InputList> list;
    const io::XmlCoeff* list_field = x.has("input_list") ? &x.require("input_list") : nullptr;
    if (list_field) {
      const std::string lp = resolve(s.base_dir, list_field->value);
      if (!paths::is_file(lp))
        throw InputError(x.where(*list_field), "input list '" + lp + "' does not exist");
      list = read_checked_list(lp);
    }
    if (const auto* ship = x.has("ship") ? &x.require("ship") : nullptr) {
      if (list && list->eqp)
        throw InputError(x.where(*ship),
                         "the ship is given both here and as EQP in the input list");
      s.ship = resolve(s.base_dir, ship->value);
      if (!paths::exists(s.ship))
        throw InputError(x.where(*ship), "ship folder/file '" + s.ship + "' does not exist");
    } else if (list && list->eqp) {
      s.ship = list_ship(*list);
    } else {
      x.require("ship");  // "missing required field 'ship'"
    }

    const auto* ap = x.find("autopilot");
    const auto* ap_sec = x.find_section("autopilot");
    if (ap && ap_sec)
      throw InputError(x.where(*ap),
                       "give the autopilot either as a file or as a section, not both");
    if ((ap || ap_sec) && list && list->autopilot)
      throw InputError(ap ? x.where(*ap) : ap_sec->where(),
                       "the autopilot is given both here and in the input list (line " +
                           std::to_string(list->autopilot->line) + ")");
    if (ap) {
      s.autopilot_file = resolve(s.base_dir, ap->value);
      if (!paths::is_file(s.autopilot_file))
        throw InputError(x.where(*ap), "autopilot file '" + s.autopilot_file + "' does not exist");
      s.autopilot = io::load_xml(s.autopilot_file);
      io::expect_root(s.autopilot, {"autopilot"});
    } else if (list && list->autopilot) {
      load_list_autopilot(s, *list);
    } else if (ap_sec) {
      s.autopilot = *ap_sec;
      s.autopilot_file = path;
      ap_sec->mark_used();  // checked when the pilot is made from it (run_scenario)
    } else {
      throw InputError(x.where(),
                       "missing required field 'autopilot' (file) or <autopilot> section");
    }
    if (list) add_list_track(s, *list);
    s.autopilot.require("type_auto");

    if (const auto* env = x.find_section("environment")) {
      s.environment = read_environment(*env, s.base_dir);
    } else {
      s.environment.where = x.where();
    }

    s.speed = x.real("speed", "m/s");
    if (s.speed < 0)
      throw InputError(x.where(x.require("speed")), "speed must be >= 0 (through the water)");
    if (x.has("rps") && x.has("rpm"))
      throw InputError(x.where(x.require("rpm")), "give either rps or rpm, not both");
    if (x.has("rps")) s.rps = x.real("rps", "1/s", "rps");
    if (x.has("rpm")) s.rps = x.real("rpm", "1/s", "rpm");
    s.x0 = x.real_or("x0", 0.0, "m");
    s.y0 = x.real_or("y0", 0.0, "m");
    s.heading = x.real_or("heading", 0.0, "rad", "deg");
    if (x.has("dt")) s.dt = x.real("dt", "s", "s");
    if (x.has("control_period")) s.control_period = x.real("control_period", "s", "s");
    if (x.has("output_period")) s.output_period = x.real("output_period", "s", "s");
    if (x.has("duration")) s.duration = x.real("duration", "s", "s");
    if (s.dt && !(*s.dt > 0)) throw InputError(x.where(x.require("dt")), "dt must be positive");
    if (s.duration && !(*s.duration > 0))
      throw InputError(x.where(x.require("duration")), "duration must be positive");
    if (x.has("stop_on_bank_contact")) {
      const long v = x.integer("stop_on_bank_contact");
      if (v != 0 && v != 1)
        throw InputError(x.where(x.require("stop_on_bank_contact")),
                         "stop_on_bank_contact must be 0 or 1");
      s.stop_on_bank_contact = v == 1;
    }
    if (x.has("bank_sampling")) {
      const std::string v = lower(x.string("bank_sampling"));
      if (v == "stage")
        s.bank_sampling = BankSampling::stage;
      else if (v == "tick")
        s.bank_sampling = BankSampling::tick;
      else if (v == "extrapolate")
        s.bank_sampling = BankSampling::extrapolate;
      else
        throw InputError(x.where(x.require("bank_sampling")),
                         "bank_sampling must be stage, tick or extrapolate, got '" + v + "'");
    }
    if (x.has("start_time"))
      s.start_time = parse_utc(x.string("start_time"), x.where(x.require("start_time")));
    s.integrator = lower(x.string_or("integrator", "rk4"));
    bool known = false;
    for (const auto& n : integrator_names()) known = known || n == s.integrator;
    if (!known)
      throw InputError(x.where(x.require("integrator")),
                       "unknown integrator '" + s.integrator + "'");
    io::check_consumed(x);
    return s;
  });
}

EnvironmentSpec uniform_environment(std::optional<double> depth, std::optional<double> ukc_pct,
                                    const std::string& what) {
  EnvironmentSpec e;
  e.where = {what, 0, ""};
  e.set_uniform_depth(depth, ukc_pct, what);
  return e;
}

namespace {

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

nlohmann::json build_summary(const Scenario& s, const RunOutput& o) {
  using nlohmann::json;
  const Particulars& p = o.ship->particulars;
  json j;
  j["scenario"] = s.name;
  j["manoeuvre"] = o.manoeuvre;
  j["autopilot_file"] = s.autopilot_file;
  j["ship"] = {{"name", p.name},   {"folder", s.ship},   {"lpp_m", p.lpp},
               {"beam_m", p.beam}, {"draft_m", p.draft}, {"scale", p.scale}};
  j["speed_ms"] = s.speed;
  j["speed_kn"] = units::to_kn(s.speed);
  j["rps"] = o.approach.rps;
  j["rpm"] = units::to_rpm(o.approach.rps);
  j["rps_source"] = o.approach.pitch_ratio ? "shaft_rps (controllable pitch)"
                    : s.rps                ? "given"
                                           : "self-propulsion";
  if (o.approach.pitch_ratio) {
    j["pitch_ratio"] = *o.approach.pitch_ratio;
    j["pitch_ratio_source"] = "self-propulsion";
  }
  j["depth_m"] = finite_or_null(o.depth);
  j["h_over_t"] = finite_or_null(o.depth / p.draft);
  j["ukc_pct"] = finite_or_null(100.0 * (o.depth / p.draft - 1.0));
  j["sinkage_m"] = o.approach.sinkage;
  j["trim_m"] = p.lpp * std::sin(o.approach.trim_angle);
  j["initial_heading_deg"] = units::to_deg(s.heading);
  j["integrator"] = o.config.integrator;
  j["dt_s"] = o.config.dt;
  j["control_period_s"] = o.config.dt * o.config.control_every;
  j["output_period_s"] = o.config.dt * o.config.output_every;
  if (s.start_time) j["start_time"] = format_utc(*s.start_time);
  if (s.water_level_offset != 0) j["water_level_offset_m"] = s.water_level_offset;
  j["status"] = o.result.failure.empty() ? "ok" : "failed";
  if (!o.result.failure.empty()) j["failure"] = o.result.failure;
  j["warnings"] = o.result.warnings;
  for (const auto& [k, v] : o.environment_notes) j["environment"][k] = v;
  j["end_reason"] = o.result.end_reason;
  j["sailed_time_s"] = o.result.sailed_time;
  j["ticks"] = o.result.ticks;
  // KPIs: at the top level (the contract keys, e.g. first_overshoot_deg) and grouped in "kpis".
  for (const auto& [k, v] : o.kpis.items()) j[k] = v;
  j["kpis"] = o.kpis;
  double max_rudder = 35.0;
  for (const auto& r : o.ship->rudders)
    max_rudder = std::min(max_rudder, units::to_deg(r.max_angle));
  if (o.result.failure.empty())
    j["imo_criteria"] = manoeuvres::imo_criteria(o.manoeuvre, o.kpis, p.lpp, s.speed, max_rudder);
  json ev = json::array();
  for (const auto& e : o.result.events)
    ev.push_back(
        {{"t_s", e.t}, {"kind", e.kind}, {"detail", e.detail}, {"x_m", e.x}, {"y_m", e.y}});
  j["events"] = ev;
  return j;
}

}  // namespace

RunOutput run_scenario(const Scenario& s, std::shared_ptr<const ShipModel> ship,
                       const RunRecording& rec) {
  RunOutput o;
  o.ship = ship ? std::move(ship) : load_ship(s.ship);
  const ShipModel& m = *o.ship;
  if (!std::isfinite(s.speed) || s.speed < 0)
    throw InputError("approach speed must be a finite number >= 0 (got " + std::to_string(s.speed) +
                     ")");
  if (s.rps && !std::isfinite(*s.rps)) throw InputError("propeller rate must be a finite number");
  if (!std::isfinite(s.heading) || !std::isfinite(s.x0) || !std::isfinite(s.y0))
    throw InputError("initial position and heading must be finite numbers");
  // Guards at the edge (docs/bad_inputs.md).
  if (std::abs(s.heading) > units::deg(kMaxAngleDeg))
    throw InputError("initial heading " + std::to_string(units::to_deg(s.heading)) +
                     " deg is not an angle (|heading| <= " + std::to_string(kMaxAngleDeg) +
                     " deg)");
  const double heading = units::wrap_2pi(s.heading);
  if (std::abs(s.x0) > kMaxCoordinate || std::abs(s.y0) > kMaxCoordinate)
    throw InputError("initial position (" + std::to_string(s.x0) + ", " + std::to_string(s.y0) +
                     ") m is beyond any waterway (|x|, |y| <= 1e7 m in the local frame)");
  if (s.rps) {
    for (const auto& p : m.propellers)
      if (p.is_main() && std::abs(*s.rps) > p.max_rps)
        throw InputError("propeller rate " + std::to_string(*s.rps * 60) +
                         " rpm is above the ship's max_rps of propeller " + std::to_string(p.id) +
                         " (" + std::to_string(p.max_rps * 60) + " rpm)");
  }
  const std::string type = s.pilot ? s.pilot->type() : manoeuvres::manoeuvre_type(s.autopilot);
  if (!(s.speed > 0) && type != "ACCELERATION")
    throw InputError("approach speed 0: a " + type +
                     " needs headway (only ACCELERATION may start from rest)");
  EnvironmentSpec env_spec = s.environment;  // + the run's absolute start and level offset
  env_spec.start_time = s.start_time;
  env_spec.water_level_offset += s.water_level_offset;
  const auto env = make_environment(env_spec, m.particulars);
  std::vector<std::string> env_warnings;
  if (const auto* ce = dynamic_cast<const ConfinedEnvironment*>(env.get())) {
    o.environment_notes = ce->notes;
    env_warnings = ce->warnings;
  }

  SimConfig& cfg = o.config;
  // Default step: the largest step <= default_dt(ship) that divides 1 s, so the default output
  // (every 1 s) falls on whole ticks (0.0833 s for a 320 m ship instead of 0.0894 s).
  // The autopilot's RunFreq (thesis Table 7.8) sets the control period unless the scenario does
  // (both: they must agree); the default step then divides that period.
  std::optional<double> control_period = s.control_period;
  if (const auto* rf = s.pilot ? nullptr : s.autopilot.find("RunFreq")) {
    const double f = s.autopilot.real("RunFreq", "1/s", "1/s");
    if (!(f > 0)) throw InputError(s.autopilot.where(*rf), "RunFreq must be > 0 Hz");
    if (control_period && std::abs(*control_period * f - 1.0) > 1e-9)
      throw InputError(s.autopilot.where(*rf),
                       "RunFreq " + rf->value +
                           " Hz disagrees with the scenario's control_period " +
                           std::to_string(*control_period) + " s");
    control_period = 1.0 / f;
  }
  const double dt_ship = default_dt(m.particulars);
  const double unit = control_period.value_or(1.0);  // default step divides this period
  cfg.dt = s.dt.value_or(dt_ship < unit ? unit / std::ceil(unit / dt_ship - 1e-9) : unit);
  if (!(cfg.dt > 0) || !std::isfinite(cfg.dt)) throw InputError("dt must be a positive number");
  cfg.control_every =
      control_period ? ticks_for_period(*control_period, cfg.dt, "control period") : 1;
  cfg.output_every = s.output_period
                         ? ticks_for_period(*s.output_period, cfg.dt, "output period")
                         : std::max(1, static_cast<int>(std::lround(1.0 / cfg.dt)));  // ~1 s
  cfg.t_max = s.duration.value_or(3600.0);
  if (!(cfg.t_max > 0) || !std::isfinite(cfg.t_max)) throw InputError("duration must be positive");
  cfg.integrator = s.integrator;
  cfg.stop_on_bank_contact = s.stop_on_bank_contact;
  cfg.bank_sampling = s.bank_sampling;

  o.approach = steady_approach(m, *env, s.speed, s.rps, heading, s.x0, s.y0);
  o.depth =
      env->sample(0.0, o.approach.init.state.eta, o.approach.init.state.nu, m.particulars).depth;
  // The ship's tables cover T/h in [0, max]: a start beyond is a clamped extrapolation.
  const double t_over_h = m.particulars.draft / o.depth;
  // (1e-3: the tables' T/h column names are rounded, e.g. "T/h=0.8333" for h/T = 1.2)
  if (std::isfinite(o.depth) && t_over_h > m.max_t_over_h() * (1 + 1e-3))
    throw InputError("water depth " + std::to_string(o.depth) + " m (T/h " +
                     std::to_string(t_over_h) + ", UKC " +
                     std::to_string(100.0 * (o.depth / m.particulars.draft - 1.0)) +
                     " %) is shallower than the ship's tables cover (T/h <= " +
                     std::to_string(m.max_t_over_h()) +
                     ", UKC >= " + std::to_string(100.0 * (1.0 / m.max_t_over_h() - 1.0)) + " %)");

  PilotContext ctx;
  ctx.model = o.ship.get();
  ctx.environment = env.get();
  ctx.jobs = s.pilot_jobs;
  ctx.base_dir =
      s.autopilot_file.empty() ? s.base_dir : fs::path(s.autopilot_file).parent_path().string();
  ctx.approach_speed = s.speed;
  ctx.approach_rps = o.approach.rps;
  ctx.initial_heading = heading;
  PilotSpecPtr spec = s.pilot;
  std::unique_ptr<Pilot> pilot;
  if (spec) {
    pilot = spec->make(ctx);
  } else {
    // A private copy of the autopilot section: the reader marks what it read, and whatever is
    // left is an unknown field (the scenario may be shared by several runs). The pilot is made
    // inside the reading: a failed check against the ship may come from a misspelt field.
    const io::XmlSection autopilot = s.autopilot;
    io::reading(autopilot, [&] {
      spec = read_pilot_spec(autopilot, ctx);
      pilot = spec->make(ctx);
    });
    io::check_consumed(autopilot);
  }
  o.manoeuvre = spec->type();

  Simulation sim(m, *env, cfg);
  // A run that went wrong reports no KPIs (its numbers would look like results).
  if (rec.keep_trajectory) {
    TrajectorySink all;
    TeeSink tee({&all, rec.sink});
    o.result = sim.run(o.approach.init, *pilot, tee);
    o.result.trajectory = all.take();
    o.kpis = o.result.failure.empty() ? manoeuvres::extract_kpis(o.result.trajectory, *spec)
                                      : nlohmann::json::object();
  } else {
    auto kpi = manoeuvres::make_kpi_sink(spec);
    TeeSink tee({kpi.get(), rec.sink});
    o.result = sim.run(o.approach.init, *pilot, tee);
    o.kpis = o.result.failure.empty() ? kpi->kpis() : nlohmann::json::object();
  }
  for (const auto& w : pilot->warnings()) o.result.warnings.push_back(w);
  for (const auto& w : env_warnings) o.result.warnings.push_back(w);
  o.summary = build_summary(s, o);
  return o;
}

void write_run_files(const RunOutput& out, const std::string& dir) {
  if (!out.result.trajectory.columns.empty())
    io::write_trajectory_csv((fs::path(dir) / "trajectory.csv").string(), out.result.trajectory);
  io::write_file_atomic((fs::path(dir) / "summary.json").string(), out.summary.dump(2) + "\n");
  std::string ev = "t [s],kind,detail,x [m],y [m]\n";
  for (const auto& e : out.result.events) {
    std::string detail = e.detail;
    for (char& c : detail)
      if (c == ',' || c == '\n') c = ';';  // keep the CSV one line per event, no quoting needed
    append_number(ev, e.t);                // shortest round-trip, whatever the magnitude
    ev += "," + e.kind + "," + detail + ",";
    append_number(ev, e.x);
    ev += ',';
    append_number(ev, e.y);
    ev += '\n';
  }
  io::write_file_atomic((fs::path(dir) / "events.csv").string(), ev);
}

void write_run(const RunOutput& out, const std::string& dir) {
  OutputFolder folder(dir);
  write_run_files(out, folder.path());
  folder.commit();
}

}  // namespace ftsim
