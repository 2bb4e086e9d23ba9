#include "ftsim/scenario/scenario_reader.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>

#include "ftsim/autopilot/io/track.hpp"
#include "ftsim/core/datetime.hpp"
#include "ftsim/core/path_checks.hpp"
#include "ftsim/core/text.hpp"
#include "ftsim/environment/environment_loader.hpp"
#include "ftsim/pilotfile/pilot_registry.hpp"
#include "ftsim/sim/integrator.hpp"

namespace ftsim {

namespace fs = std::filesystem;

namespace {

using text::lower;
using text::resolve;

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
void load_list_autopilot(Scenario& s, io::XmlSection& autopilot, const autopilot::InputList& list) {
  s.autopilot_file = list.autopilot->path;
  if (!paths::is_file(s.autopilot_file))
    throw InputError({list.file, list.autopilot->line, "autopilot path"},
                     "autopilot file '" + s.autopilot_file + "' does not exist");
  autopilot = io::load_xml(s.autopilot_file);
  io::expect_root(autopilot, {"autopilot"});
}

/// The folder an autopilot's relative paths resolve against: its file's, or the scenario's.
std::string autopilot_dir(const Scenario& s) {
  return s.autopilot_file.empty() ? s.base_dir : fs::path(s.autopilot_file).parent_path().string();
}

/// The track of a TRACKCONTROL / VOLG_BAAN run: the ALG entry (an absolute path), unless the
/// autopilot file names one itself (both: an error).
void add_list_track(io::XmlSection& autopilot, const autopilot::InputList& list) {
  if (!list.alg) return;
  if (const auto* t = autopilot.find("track"))
    throw InputError(autopilot.where(*t),
                     "the track is given both here and as ALG in the input list " + list.file);
  io::XmlCoeff c;
  c.name = "track";
  c.type = "string";
  c.value = fs::absolute(list.alg->path).lexically_normal().string();
  c.line = list.alg->line;
  autopilot.coeffs.push_back(c);
}

}  // namespace

PilotSpecPtr read_autopilot(const io::XmlSection& file, const std::string& base_dir) {
  // A private copy: the reader marks what it read, and whatever is left is an unknown field.
  const io::XmlSection section = file;
  PilotContext ctx;  // no ship yet: what needs it is checked by prepare (for_ship, make)
  ctx.base_dir = base_dir;
  PilotSpecPtr spec;
  io::reading(section, [&] { spec = read_pilot_spec(section, ctx); });
  io::check_consumed(section);
  return spec;
}

PilotSpecPtr load_autopilot(const std::string& path) {
  const io::XmlSection file = io::load_xml(path);
  io::expect_root(file, {"autopilot"});
  return read_autopilot(file, fs::path(path).parent_path().string());
}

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
  io::XmlSection autopilot;
  load_list_autopilot(s, autopilot, list);
  add_list_track(autopilot, list);
  const auto& ta = autopilot.require("type_auto");
  const std::string type = text::upper(ta.value);
  if ((type == "TRACKCONTROL" || type == "VOLG_BAAN") && !list.alg && !autopilot.find("track"))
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
  s.pilot = read_autopilot(autopilot, autopilot_dir(s));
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
    io::XmlSection autopilot;
    if (ap) {
      s.autopilot_file = resolve(s.base_dir, ap->value);
      if (!paths::is_file(s.autopilot_file))
        throw InputError(x.where(*ap), "autopilot file '" + s.autopilot_file + "' does not exist");
      autopilot = io::load_xml(s.autopilot_file);
      io::expect_root(autopilot, {"autopilot"});
    } else if (list && list->autopilot) {
      load_list_autopilot(s, autopilot, *list);
    } else if (ap_sec) {
      autopilot = *ap_sec;
      s.autopilot_file = path;
      ap_sec->mark_used();  // read on its own below (read_autopilot, strictly)
    } else {
      throw InputError(x.where(),
                       "missing required field 'autopilot' (file) or <autopilot> section");
    }
    if (list) add_list_track(autopilot, *list);
    autopilot.require("type_auto");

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
    if (!IntegratorRegistry::instance().has(s.integrator))
      IntegratorRegistry::instance().get(s.integrator, "integrator",
                                         x.where(x.require("integrator")));  // throws
    io::check_consumed(x);
    // The autopilot, read once into its typed spec (strict; the ship's checks come in prepare).
    s.pilot = read_autopilot(autopilot, autopilot_dir(s));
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

}  // namespace ftsim
