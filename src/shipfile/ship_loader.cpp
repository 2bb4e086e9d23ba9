#include "ftsim/shipfile/ship_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "ftsim/core/path_checks.hpp"
#include "ftsim/core/text.hpp"
#include "ftsim/core/units.hpp"
#include "ftsim/model/hydrostatics.hpp"
#include "ftsim/model/plausibility.hpp"

namespace ftsim {

namespace fs = std::filesystem;

Particulars read_particulars(const io::XmlSection& s) {
  Particulars p;
  p.lpp = s.real("Lpp", "m");
  p.beam = s.real("B", "m");
  p.draft = s.real("T", "m");
  p.draft_fore = s.real_or("T_F", p.draft, "m");
  p.draft_aft = s.real_or("T_A", p.draft, "m");
  p.volume = s.real("volume", "m3");
  p.rho = s.real_or("rho", 1025.0, "kg/m3");
  p.mass = p.rho * p.volume;
  p.xg = s.real_or("xG", 0.0, "m");
  if (s.has("zG"))
    p.zg = s.real("zG", "m");
  else
    p.zg = p.draft - s.real("KG", "m");  // z down from the waterline
  p.scale = s.real_or("scale", 1.0);
  auto inertia = [&](const char* big, const char* radius, double fallback_radius) {
    if (s.has(big)) return s.real(big, "kg m2");
    const double k = s.has(radius) ? s.real(radius, "m") : fallback_radius;
    return p.mass * k * k;
  };
  // Inertia about the centre of gravity in the file, converted to the origin (parallel axes).
  const double ixx_g = inertia("Ixx", "kxx", 0.34 * p.beam);
  const double iyy_g = inertia("Iyy", "kyy", 0.25 * p.lpp);
  const double izz_g = inertia("Izz", "kzz", 0.25 * p.lpp);
  p.ixx = ixx_g + p.mass * p.zg * p.zg;
  p.iyy = iyy_g + p.mass * (p.xg * p.xg + p.zg * p.zg);
  p.izz = izz_g + p.mass * p.xg * p.xg;
  p.ixz = s.real_or("Ixz", 0.0, "kg m2") + p.mass * p.xg * p.zg;
  p.waterplane_area = s.real("Aw", "m2");
  p.gm_t = s.real("GM_T", "m");
  p.gm_l = s.real("GM_L", "m");
  const auto where = s.where();
  for (auto [v, n] : {std::pair{p.lpp, "Lpp"},
                      {p.beam, "B"},
                      {p.draft, "T"},
                      {p.volume, "volume"},
                      {p.waterplane_area, "Aw"}})
    if (!(v > 0)) throw InputError(where, std::string(n) + " must be positive");
  if (!(p.gm_t > 0)) throw InputError(where, "GM_T must be positive (the ship would capsize)");
  return p;
}

namespace {

RudderSpec read_rudder(const io::XmlSection& s) {
  RudderSpec r;
  const auto id = s.attribute("id");
  if (!id) throw InputError(s.where(), "rudder without id attribute");
  r.id = static_cast<int>(io::parse_integer(*id, s.where()));
  r.x = s.real("x", "m");
  r.y = s.real_or("y", 0.0, "m");
  r.z = s.real_or("z", 0.0, "m");
  r.area = s.real("area", "m2");
  r.span = s.real("span", "m");
  r.max_angle = s.real("max_angle", "rad", "deg");
  r.max_rate = s.real("max_rate", "rad/s", "deg/s");
  r.delay = s.real_or("delay", 0.0, "s", "s");
  if (!(r.delay >= 0)) throw InputError(s.where(*s.find("delay")), "rudder delay must be >= 0 s");
  if (!(r.area > 0) || !(r.span > 0) || !(r.max_angle > 0) || !(r.max_rate > 0))
    throw InputError(s.where(), "rudder area, span, max_angle and max_rate must be positive");
  return r;
}

/// pitch_control fixed | cpp and the fields of a controllable-pitch propeller: its constant
/// shaft rate, the pitch ratio its open-water tables belong to, and the pitch actuator's rate.
void read_pitch_control(const io::XmlSection& s, PropellerSpec& p, double scale) {
  const std::string pc = text::lower(s.string_or("pitch_control", "fixed"));
  if (pc != "fixed" && pc != "cpp") {
    const std::string near = io::nearest_name(pc, {"fixed", "cpp"});
    throw InputError(s.where(*s.find("pitch_control")),
                     "pitch_control must be 'fixed' or 'cpp' (controllable pitch), found '" + pc +
                         "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
  }
  p.pitch_control = pc == "cpp" ? PitchControl::Cpp : PitchControl::Fixed;
  if (s.has("design_pitch_ratio")) {
    p.design_pitch_ratio = s.real("design_pitch_ratio", "-");
    if (!(p.design_pitch_ratio > 0 && p.design_pitch_ratio < 5))
      throw InputError(s.where(*s.find("design_pitch_ratio")),
                       "design_pitch_ratio (P/D at 0.7 R) must lie in (0, 5)");
  }
  if (!p.is_cpp()) {
    // A CPP field on a fixed-pitch propeller means pitch_control was forgotten: the autopilot's
    // toeren cells would then be read as rates.
    for (const char* f : {"shaft_rps", "max_pitch_rate"})
      if (s.has(f))
        throw InputError(s.where(*s.find(f)),
                         std::string(f) +
                             " is a field of a controllable-pitch propeller: add <coeff "
                             "name=\"pitch_control\" type=\"string\" value=\"cpp\"/> or drop it");
    return;
  }
  const SourceLocation w = s.where(*s.find("pitch_control"));
  if (!p.is_main())
    throw InputError(w,
                     "pitch_control cpp is for main propellers; a bow or stern thruster is "
                     "set by its rate");
  if (!s.has("design_pitch_ratio"))
    throw InputError(s.where(),
                     "pitch_control cpp: missing required field 'design_pitch_ratio' "
                     "(P/D at 0.7 R that the propeller's open-water tables belong to)");
  if (!s.has("shaft_rps"))
    throw InputError(s.where(),
                     "pitch_control cpp: missing required field 'shaft_rps' (the "
                     "constant shaft rate, unit rps or rpm)");
  p.shaft_rps = s.real("shaft_rps", "1/s", "rps");
  if (!(p.shaft_rps > 0) || p.shaft_rps > p.max_rps)
    throw InputError(s.where(*s.find("shaft_rps")),
                     "shaft_rps must be > 0 and <= max_rps (" + std::to_string(p.max_rps) + ")");
  // Froude scaling: a model-scale ship file's time runs sqrt(scale) faster.
  p.max_pitch_rate = kDefaultMaxPitchRate * std::sqrt(scale);
  if (s.has("max_pitch_rate")) {
    p.max_pitch_rate = s.real("max_pitch_rate", "1/s", "1/s");
    if (!(p.max_pitch_rate > 0))
      throw InputError(s.where(*s.find("max_pitch_rate")),
                       "max_pitch_rate (P/D per second) must be > 0");
  }
}

PropellerSpec read_propeller(const io::XmlSection& s, double scale) {
  PropellerSpec p;
  const auto id = s.attribute("id");
  if (!id) throw InputError(s.where(), "propeller without id attribute");
  p.id = static_cast<int>(io::parse_integer(*id, s.where()));
  p.x = s.real("x", "m");
  p.y = s.real_or("y", 0.0, "m");
  p.z = s.real_or("z", 0.0, "m");
  p.diameter = s.real("diameter", "m");
  p.max_rps = s.real("max_rps", "1/s", "rps");
  p.max_rps_rate = s.real_or("max_rps_rate", 0.0, "1/s");
  const std::string hand = s.string_or("handedness", "right");
  if (hand != "right" && hand != "left")
    throw InputError(s.where(), "handedness must be 'right' or 'left', found '" + hand + "'");
  p.right_handed = hand == "right";
  const std::string kind = s.string_or("kind", "main");
  if (kind == "bow")
    p.kind = PropellerKind::Bow;
  else if (kind == "stern")
    p.kind = PropellerKind::Stern;
  else if (kind != "main")
    throw InputError(s.where(*s.find("kind")),
                     "propeller kind must be 'main', 'bow' or 'stern', found '" + kind + "'");
  if (!(p.diameter > 0) || !(p.max_rps > 0))
    throw InputError(s.where(), "propeller diameter and max_rps must be positive");
  read_pitch_control(s, p, scale);
  return p;
}

/// <engine>: the telegraph table (position; rpm_full [; rpm_model; fraction]) and its names.
std::vector<TelegraphPosition> read_engine(const io::XmlSection& s, double scale) {
  std::vector<TelegraphPosition> out;
  const io::XmlTable& t = s.require_table("telegraph");
  const bool cpp_table = t.find_col("pitch_ratio").has_value();
  std::vector<std::string> names;
  if (s.has("telegraph_names")) {
    // "1 full, 2 harbour full, ..." -> the words after each number
    const std::string all = s.string("telegraph_names");
    std::size_t b = 0;
    while (b <= all.size()) {
      std::size_t e = all.find(',', b);
      if (e == std::string::npos) e = all.size();
      std::string item = all.substr(b, e - b);
      const auto k = item.find_first_not_of(" 0123456789");
      names.push_back(k == std::string::npos ? "" : item.substr(k));
      b = e + 1;
    }
  }
  for (std::size_t r = 0; r < t.rows(); ++r) {
    TelegraphPosition p;
    p.position = static_cast<int>(t.integer(r, "position"));
    // rpm_full is the full-scale rate; a model-scale ship file runs at sqrt(scale) times it.
    // A CPP ship's table may leave out the rates (its shaft rate is constant: check_cpp).
    p.rps = cpp_table && !t.find_col("rpm_full")
                ? std::numeric_limits<double>::quiet_NaN()
                : t.number(r, "rpm_full", "1/s", "rpm") * std::sqrt(scale);
    if (cpp_table) {
      p.pitch_ratio = t.number(r, "pitch_ratio", "-");
      if (!(std::abs(p.pitch_ratio) < 5))
        throw InputError(t.where(r), "telegraph pitch_ratio must lie in (-5, 5)");
    }
    if (t.find_col("rpm_model")) {
      const double model = t.number(r, "rpm_model", "1/s", "rpm");
      (void)model;  // documented in the file; the full-scale rate is authoritative
    }
    p.fraction = t.find_col("fraction") ? t.number(r, "fraction", "-") : 0.0;
    if (p.position >= 1 && static_cast<std::size_t>(p.position) <= names.size())
      p.name = names[static_cast<std::size_t>(p.position - 1)];
    if (!(p.rps > 0) && !(cpp_table && std::isnan(p.rps)))
      throw InputError(t.where(r), "telegraph rpm_full must be positive");
    for (const auto& q : out)
      if (q.position == p.position)
        throw InputError(t.where(r),
                         "telegraph position " + std::to_string(p.position) + " given twice");
    out.push_back(p);
  }
  if (out.empty()) throw InputError(t.where(), "telegraph table has no rows");
  return out;
}

/// A ship with controllable-pitch propellers: all main propellers CPP, the telegraph table gives
/// each position's pitch ratio, its rates (if given) are the constant shaft rate.
void check_cpp(ShipModel& m, const io::XmlSection& root) {
  const bool cpp = m.has_cpp();
  const io::XmlSection* engine = root.find_section("engine");
  const bool table_has_pitch = !m.telegraph.empty() && std::isfinite(m.telegraph[0].pitch_ratio);
  if (!cpp) {
    if (table_has_pitch)
      throw InputError(engine->where(),
                       "the telegraph table has a pitch_ratio column but no "
                       "propeller has pitch_control cpp");
    return;
  }
  const PropellerSpec* first = nullptr;
  for (const auto& p : m.propellers) {
    if (!p.is_main()) continue;
    if (!p.is_cpp())
      throw InputError(root.where(), "propeller " + std::to_string(p.id) +
                                         " is fixed-pitch but another main propeller is "
                                         "controllable-pitch: ftsim's engine orders, speed "
                                         "control and self-propulsion act on all main "
                                         "propellers alike; make them all cpp or all fixed");
    if (!first) first = &p;
    if (p.shaft_rps != first->shaft_rps)
      throw InputError(root.where(), "the controllable-pitch propellers " +
                                         std::to_string(first->id) + " and " +
                                         std::to_string(p.id) +
                                         " have different shaft_rps: one engine telegraph "
                                         "table serves them all, give them one shaft rate");
  }
  if (!table_has_pitch)
    throw InputError(engine ? engine->where() : root.where(),
                     "propeller " + std::to_string(first->id) +
                         " has pitch_control cpp: the ship needs an <engine> telegraph table "
                         "with a pitch_ratio column (P/D per telegraph position; thesis "
                         "10.2.2.2: the autopilot's toeren cell is then a telegraph position)");
  for (auto& t : m.telegraph) {
    if (!std::isnan(t.rps) && std::abs(t.rps - first->shaft_rps) > 1e-6 * first->shaft_rps)
      throw InputError(engine->where(),
                       "telegraph position " + std::to_string(t.position) + " gives rpm_full " +
                           std::to_string(t.rps * 60) +
                           " rpm (at the ship's scale) but the "
                           "controllable-pitch shaft rate is " +
                           std::to_string(first->shaft_rps * 60) +
                           " rpm: a rate varying with the position (combinator) is not "
                           "modelled; leave rpm_full out or give the shaft rate");
    t.rps = first->shaft_rps;
  }
}

/// One place decides each heave/roll/pitch added mass and damping (docs/tabular_model.md): two
/// components giving the same term would count it twice; with a hydrostatics component every
/// term must be given by one.
void check_vertical_terms(const ShipModel& m, const io::XmlSection& root) {
  static const char* hull_names[6] = {"Z_wdot", "K_pdot", "M_qdot", "Z_w", "K_p", "M_q"};
  const ForceComponent* owner[6] = {};
  for (const auto& c : m.components())
    for (unsigned i = 0; i < 6; ++i)
      if (c->provides() & (1u << i)) {
        if (owner[i])
          throw InputError(root.where(), std::string("the ") + vertical_term_name(1u << i) +
                                             " is given by both '" + std::string(owner[i]->name()) +
                                             "' and '" + std::string(c->name()) +
                                             "': it would be counted twice; give it in one of "
                                             "them (docs/tabular_model.md)");
        owner[i] = c.get();
      }
  if (!m.find_component("hydrostatics")) return;
  for (unsigned i = 0; i < 6; ++i)
    if (!owner[i])
      throw InputError(root.where(), std::string("hydrostatics: missing required field '") +
                                         kHydrostaticsFields[i] + "' (the " +
                                         vertical_term_name(1u << i) +
                                         " is given by no component; or give " + hull_names[i] +
                                         " in the tabular hull)");
}

/// One plausibility check of a loaded ship: value against (lo, hi), read from `field` of
/// <particulars> or of rudder `rudder` (0 = the particulars).
struct PlausibilityCheck {
  std::string name;  // the name accept_implausible lists
  double value, lo, hi;
  std::string what, field;
  int rudder = 0;
  bool fails() const { return !(value > lo && value < hi); }
  std::string message() const {
    auto num = [](double v) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.4g", v);
      return std::string(buf);
    };
    return what + " = " + num(value) + " is outside the plausible range (" +
           num(std::max(lo, 0.0)) + ", " + num(hi) + ")";
  }
};

const std::set<std::string> kPlausibilityChecks = {
    "C_B", "L/B", "kxx", "kyy", "kzz", "KG", "xG", "GM_T", "GM_L", "Aw", "max_angle", "max_rate"};

/// The checks (docs/bad_inputs.md, "Plausibility at load"), from the loaded model alone.
std::vector<PlausibilityCheck> plausibility_checks(const ShipModel& m) {
  const Particulars& p = m.particulars;
  const double L = p.lpp, B = p.beam, T = p.draft;
  const double zg2 = p.zg * p.zg, xg2 = p.xg * p.xg;
  // The radius of gyration about G from the inertia about the origin (parallel axes; a
  // remainder within rounding of the transfer term is 0, as the file gave).
  auto radius = [&](double inertia, double transfer) {
    const double r = inertia - p.mass * transfer;
    return r > 1e-9 * std::abs(inertia) ? std::sqrt(r / p.mass) : 0.0;
  };
  std::vector<PlausibilityCheck> c = {
      {"C_B", p.volume / (L * B * T), 0.3, 1.0, "block coefficient C_B = volume / (Lpp B T)",
       "volume"},
      {"L/B", L / B, 1.5, 20.0, "Lpp / B", "B"},
      {"kxx", radius(p.ixx, zg2) / B, 0.2, 0.5, "roll radius of gyration kxx / B", "kxx"},
      {"kyy", radius(p.iyy, xg2 + zg2) / L, 0.15, 0.4, "pitch radius of gyration kyy / Lpp", "kyy"},
      {"kzz", radius(p.izz, xg2) / L, 0.15, 0.4, "yaw radius of gyration kzz / Lpp", "kzz"},
      // KG above the keel within the hull: no ship's depth reaches its beam.
      {"KG", (p.draft - p.zg) / B, 0.0, 1.0, "KG / B (centre of gravity above the keel)", "KG"},
      {"xG", std::abs(p.xg) / L, -1.0, 0.1, "|xG| / Lpp (centre of gravity from amidships)", "xG"},
      {"GM_T", p.gm_t / B, 0.0, 1.0, "GM_T / B", "GM_T"},
      {"GM_L", p.gm_l / L, 0.0, 10.0, "GM_L / Lpp", "GM_L"},
      {"Aw", p.waterplane_area / (L * B), 0.3, 1.0 + 1e-9, "waterplane coefficient Aw / (Lpp B)",
       "Aw"}};
  // A steering gear: conventional rudders reach 35 deg, flap and Schilling rudders 70; SOLAS asks
  // 35 to 30 deg in 28 s (2.3 deg/s), fast gears turn a few times that. Rates at full scale (a
  // model-scale file runs sqrt(scale) faster).
  for (const RudderSpec& r : m.rudders) {
    const std::string id = "rudder " + std::to_string(r.id) + " ";
    c.push_back({"max_angle", units::to_deg(r.max_angle), 0.0, 90.0 + 1e-9, id + "max_angle (deg)",
                 "max_angle", r.id});
    c.push_back({"max_rate", units::to_deg(r.max_rate) / std::sqrt(p.scale), 1.0 - 1e-9, 20.0,
                 id + "max_rate at full scale (deg/s)", "max_rate", r.id});
  }
  return c;
}

/// Plausibility at load: a failed check is an InputError at its field unless <particulars>
/// lists its name in accept_implausible (then implausible_values() lists it for the summary).
void check_plausible(const ShipModel& m, const io::XmlSection& root) {
  const io::XmlSection& ps = root.require_section("particulars");
  std::set<std::string> accepted;
  if (ps.has("accept_implausible")) {
    const io::XmlCoeff& c = ps.require("accept_implausible");
    std::string item;
    std::stringstream ss(c.value);
    while (ss >> item) {
      while (!item.empty() && item.back() == ',') item.pop_back();
      if (item.empty()) continue;
      if (!kPlausibilityChecks.count(item)) {
        const std::string near = io::nearest_name(item, kPlausibilityChecks);
        throw InputError(ps.where(c), "accept_implausible: unknown check '" + item + "'" +
                                          (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                                          "; the checks are C_B, L/B, kxx, kyy, kzz, KG, xG, "
                                          "GM_T, GM_L, Aw, max_angle, max_rate");
      }
      accepted.insert(item);
    }
  }
  const auto rudders = root.sections_named("rudder");
  for (const auto& c : plausibility_checks(m)) {
    if (!c.fails() || accepted.count(c.name)) continue;
    const io::XmlSection& s = c.rudder > 0 && static_cast<std::size_t>(c.rudder) <= rudders.size()
                                  ? *rudders[static_cast<std::size_t>(c.rudder - 1)]
                                  : ps;
    // The field as the file gives it (Ixx for kxx, zG for KG), else the section.
    std::string field = c.field;
    if (c.field == "KG" && ps.has("zG")) field = "zG";
    if (c.field.size() == 3 && c.field[0] == 'k' && ps.has("I" + c.field.substr(1)))
      field = "I" + c.field.substr(1);
    const io::XmlCoeff* f = s.find(field);
    throw InputError(f ? s.where(*f) : s.where(),
                     c.message() + ": check the value and its unit, or add '" + c.name +
                         "' to <coeff name=\"accept_implausible\" type=\"string\"/> in "
                         "<particulars> to run it anyway (a warning in the summary)");
  }
}

}  // namespace

std::vector<std::string> implausible_values(const ShipModel& m) {
  std::vector<std::string> out;
  for (const auto& c : plausibility_checks(m))
    if (c.fails())
      out.push_back("ship '" + m.particulars.name + "' (" + m.source_dir + "): " + c.message() +
                    " (accepted: accept_implausible)");
  return out;
}

std::shared_ptr<const ShipModel> load_ship(const std::string& path) {
  fs::path file(path);
  if (paths::is_folder(file)) file /= "ship.xml";
  if (!paths::is_file(file)) throw InputError({file.string(), 0, ""}, "ship file not found");
  const fs::path dir = file.parent_path();
  return load_ship(file.string(), io::load_xml(file.string()),
                   [&](const std::string& name) { return io::load_xml((dir / name).string()); });
}

std::shared_ptr<const ShipModel> load_ship(const std::string& path, const io::XmlSection& root,
                                           const ShipFileReader& read_file) {
  const fs::path file(path);
  io::expect_root(root, {"ship"});
  return io::reading(root, [&] {
    auto model = std::make_shared<ShipModel>();
    model->source_dir = file.parent_path().string();
    model->provenance = root.string_or("provenance", "");
    model->particulars = read_particulars(root.require_section("particulars"));
    model->particulars.name =
        root.attribute("name").value_or(file.parent_path().filename().string());
    if (const auto* e = root.find_section("engine"))
      model->telegraph = read_engine(*e, model->particulars.scale);
    for (const auto* s : root.sections_named("rudder")) model->rudders.push_back(read_rudder(*s));
    for (const auto* s : root.sections_named("propeller"))
      model->propellers.push_back(read_propeller(*s, model->particulars.scale));
    for (std::size_t i = 0; i < model->rudders.size(); ++i)
      if (model->rudders[i].id != static_cast<int>(i + 1))
        throw InputError(root.where(), "rudder ids must be 1, 2, ... in order");
    for (std::size_t i = 0; i < model->propellers.size(); ++i)
      if (model->propellers[i].id != static_cast<int>(i + 1))
        throw InputError(root.where(), "propeller ids must be 1, 2, ... in order");
    for (const auto* s : root.sections_named("component")) {
      const auto type = s->attribute("type");
      if (!type) throw InputError(s->where(), "component without type attribute");
      const auto& factory = ComponentRegistry::instance().get(*type, "component type", s->where());
      if (const auto ext = s->attribute("file")) {
        if (!s->coeffs.empty() || !s->tables.empty() || !s->sections.empty())
          throw InputError(s->where(), "component with file=\"" + *ext +
                                           "\" has content of its own: put it in the file");
        io::XmlSection sub = read_file(*ext);
        io::expect_root(sub, {"component"});
        if (const auto sub_type = sub.attribute("type"); sub_type && *sub_type != *type)
          throw InputError(sub.where(), "component file has type '" + *sub_type +
                                            "', the ship file references it as '" + *type + "'");
        // The referencing element's attributes (e.g. propeller="1") apply to the loaded section.
        for (const auto& a : s->attributes)
          if (!sub.attribute(a.first)) sub.attributes.push_back(a);
        sub.attribute("type");
        sub.attribute("file");
        model->add_component(factory(sub, *model));
        io::check_consumed(sub);
        s->mark_used();  // its attributes were handed to the file's section and checked there
      } else {
        model->add_component(factory(*s, *model));
      }
    }
    if (model->components().empty()) throw InputError(root.where(), "ship has no force components");
    check_cpp(*model, root);
    check_vertical_terms(*model, root);
    check_plausible(*model, root);
    io::check_consumed(root);
    return std::shared_ptr<const ShipModel>(model);
  });
}

}  // namespace ftsim
