// Readers of the force components hydrostatics, bank, squat, wind and lateral_thruster
// (model/hydrostatics.hpp, model/force_components.hpp; formats in their model sources).
#include <cmath>
#include <numbers>

#include "ftsim/model/force_components.hpp"
#include "ftsim/shipfile/component_readers.hpp"
#include "ftsim/shipfile/ship_loader.hpp"

namespace ftsim {

HydrostaticsCoefficients read_hydrostatics(const io::XmlSection& s) {
  HydrostaticsCoefficients c;
  // Each field may be left out when another component (the tabular hull's Z_wdot, K_pdot,
  // M_qdot, Z_w, K_p, M_q) gives that term; load_ship checks that exactly one component does.
  double* fields[6] = {&c.heave_added_mass, &c.roll_added_inertia, &c.pitch_added_inertia,
                       &c.heave_damping,    &c.roll_damping,       &c.pitch_damping};
  for (unsigned i = 0; i < 6; ++i)
    if (s.has(kHydrostaticsFields[i])) {
      *fields[i] = s.real(kHydrostaticsFields[i]);
      c.given |= 1u << i;
    }
  for (double a : {c.heave_added_mass, c.roll_added_inertia, c.pitch_added_inertia})
    if (!(a >= 0)) throw InputError(s.where(), "hydrostatics: added-mass fractions must be >= 0");
  for (double z : {c.heave_damping, c.roll_damping, c.pitch_damping})
    if (!(z >= 0 && z < 1))
      throw InputError(s.where(),
                       "hydrostatics: damping (fraction of critical) must lie in [0, 1)");
  return c;
}

namespace {
const ComponentRegistrar kHydrostatics("hydrostatics", [](const io::XmlSection& s,
                                                          const ShipModel& m) {
  return std::unique_ptr<ForceComponent>(std::make_unique<Hydrostatics>(read_hydrostatics(s), m));
});
}  // namespace

namespace {

bool flag(const io::XmlSection& s, const std::string& name, bool fallback) {
  if (!s.has(name)) return fallback;
  const std::string v = s.string(name);
  if (v == "true" || v == "1" || v == "yes") return true;
  if (v == "false" || v == "0" || v == "no") return false;
  throw InputError(s.where(*s.find(name)), "expected true or false, found '" + v + "'");
}

const ComponentRegistrar kBank("bank", [](const io::XmlSection& s, const ShipModel& m) {
  BankCoefficients c;
  c.a_y0 = s.real("a_y0");
  c.a_y1 = s.real("a_y1");
  c.a_yT = s.real("a_yT");
  c.a_n0 = s.real("a_n0");
  c.a_n1 = s.real("a_n1");
  c.a_nT = s.real("a_nT");
  c.c_infl0 = s.real_or("c_infl0", c.c_infl0);
  c.c_infl1 = s.real_or("c_infl1", c.c_infl1);
  if (!(c.c_infl0 > 0.5) || !(c.c_infl1 >= 0))
    throw InputError(s.where(), "bank influence width coefficients must give y_infl > B/2");
  return make_bank_component(c, m);
});

const ComponentRegistrar kSquat("squat", [](const io::XmlSection& s, const ShipModel& m) {
  SquatCoefficients c;
  c.c_sinkage = s.real_or("c_sinkage", c.c_sinkage);
  c.c_trim = s.real_or("c_trim", c.c_trim);
  c.channel_factor = flag(s, "channel_factor", true);
  c.fr_max = s.real_or("fr_max", c.fr_max);
  if (!(c.c_sinkage >= 0)) throw InputError(s.where(), "c_sinkage must be >= 0");
  if (!(c.fr_max > 0 && c.fr_max < 1)) throw InputError(s.where(), "fr_max must be in (0, 1)");
  const double zeta = s.real_or("damping_ratio", 0.5);
  const auto& p = m.particulars;
  if (!(p.waterplane_area > 0) || !(p.gm_l > 0) || !(p.volume > 0))
    throw InputError(s.where(), "squat needs the particulars Aw, GM_L and volume > 0");
  return make_squat_component(c, flag(s, "restoring", false), zeta, m);
});

const ComponentRegistrar kWind("wind", [](const io::XmlSection& s, const ShipModel& m) {
  const double af = s.real("frontal_area", "m2");
  const double al = s.real("lateral_area", "m2");
  const double len = s.real_or("length", m.particulars.lpp, "m");
  if (!(af > 0) || !(al > 0) || !(len > 0))
    throw InputError(s.where(), "wind areas and length must be positive");
  const io::XmlTable& t = s.require_table("windage");
  const auto ang = t.column("angle", "rad", "deg");
  if (ang.size() < 2 || std::abs(ang.front()) > 1e-9 ||
      std::abs(ang.back() - std::numbers::pi) > 1e-9)
    throw InputError(t.where(), "windage angles must run from 0 to 180 deg");
  math::Axis axis{ang, math::EdgePolicy::Clamp, 0.0, "apparent wind angle"};
  return make_wind_component({af, al, len, math::Table1D(axis, t.column("cx", "-"), t.where()),
                              math::Table1D(axis, t.column("cy", "-"), t.where()),
                              math::Table1D(axis, t.column("cn", "-"), t.where())});
});

const ComponentRegistrar kLateralThruster("lateral_thruster", [](const io::XmlSection& sec,
                                                                 const ShipModel& m) {
  LateralThrusterCoefficients c;
  const auto id = sec.attribute("propeller");
  if (!id) throw InputError(sec.where(), "lateral_thruster needs a propeller=\"<id>\" attribute");
  const long k = io::parse_integer(*id, sec.where());
  if (k < 1 || k > static_cast<long>(m.propellers.size()))
    throw InputError(sec.where(), "propeller " + *id + " is not defined in the ship");
  const PropellerSpec& p = m.propellers[static_cast<std::size_t>(k - 1)];
  if (p.kind != PropellerKind::Bow && p.kind != PropellerKind::Stern)
    throw InputError(sec.where(), "lateral_thruster on propeller " + *id +
                                      ", whose kind is not bow or stern (set <coeff name=\"kind\" "
                                      "type=\"string\" value=\"bow\"/> in the <propeller>)");
  c.propeller = static_cast<std::size_t>(k - 1);
  c.bollard_thrust = sec.real("bollard_thrust", "N", "N");
  if (!(c.bollard_thrust > 0)) throw InputError(sec.where(), "bollard_thrust must be > 0");
  if (const io::XmlTable* t = sec.find_table("speed_factor")) {
    math::Axis a;
    a.name = "speed_factor:U/u_jet";
    a.breakpoints = t->column("U/u_jet", "-");
    c.speed_factor = math::Table1D(a, t->column("factor", "-"), t->where());
  }
  return make_lateral_thruster(std::move(c));
});

}  // namespace
}  // namespace ftsim
