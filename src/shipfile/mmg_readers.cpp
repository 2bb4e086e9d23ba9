// Readers of the MMG components (model/mmg.hpp): mmg_hull, mmg_propeller, mmg_rudder.
#include "component_index.hpp"
#include "ftsim/shipfile/component_readers.hpp"
#include "ftsim/shipfile/ship_loader.hpp"

namespace ftsim {

MmgHullCoefficients read_mmg_hull(const io::XmlSection& s) {
  MmgHullCoefficients c;
  // Every coefficient is required: a missing or garbled one is an InputError naming it.
  c.r0 = s.real("R0");
  c.xvv = s.real("Xvv");
  c.xvr = s.real("Xvr");
  c.xrr = s.real("Xrr");
  c.xvvvv = s.real("Xvvvv");
  c.yv = s.real("Yv");
  c.yr = s.real("Yr");
  c.yvvv = s.real("Yvvv");
  c.yvvr = s.real("Yvvr");
  c.yvrr = s.real("Yvrr");
  c.yrrr = s.real("Yrrr");
  c.nv = s.real("Nv");
  c.nr = s.real("Nr");
  c.nvvv = s.real("Nvvv");
  c.nvvr = s.real("Nvvr");
  c.nvrr = s.real("Nvrr");
  c.nrrr = s.real("Nrrr");
  c.mx = s.real("mx");
  c.my = s.real("my");
  c.jz = s.real("Jz");
  c.z_h = s.real("z_H", "m");
  if (!(c.mx >= 0) || !(c.my >= 0) || !(c.jz >= 0))
    throw InputError(s.where(), "mmg_hull: added masses mx, my, Jz must not be negative");
  if (!(c.r0 >= 0))
    throw InputError(s.where(), "mmg_hull: R0 (resistance coefficient) must not be negative");
  return c;
}

MmgPropellerCoefficients read_mmg_propeller(const io::XmlSection& s) {
  MmgPropellerCoefficients c;
  c.t_p = s.real("t_P");
  c.w_p0 = s.real("w_P0");
  c.k0 = s.real("k0");
  c.k1 = s.real("k1");
  c.k2 = s.real("k2");
  c.c1 = s.real("C1");
  c.c2_pos = s.real("C2_pos");
  c.c2_neg = s.real("C2_neg");
  if (!(c.t_p >= 0 && c.t_p < 1) || !(c.w_p0 >= 0 && c.w_p0 < 1))
    throw InputError(s.where(), "mmg_propeller: t_P and w_P0 must lie in [0, 1)");
  if (!(c.c1 >= 0) || !(c.c2_pos > 0) || !(c.c2_neg > 0))
    throw InputError(s.where(), "mmg_propeller: C1 must be >= 0 and C2_pos, C2_neg > 0");
  if (!(c.k0 > 0)) throw InputError(s.where(), "mmg_propeller: k0 (K_T at J = 0) must be > 0");
  return c;
}

MmgRudderCoefficients read_mmg_rudder(const io::XmlSection& s) {
  MmgRudderCoefficients c;
  c.t_r = s.real("t_R");
  c.a_h = s.real("a_H");
  c.x_h = s.real("x_H");
  c.gamma_pos = s.real("gamma_R_pos");
  c.gamma_neg = s.real("gamma_R_neg");
  c.l_r = s.real("l_R");
  c.epsilon = s.real("epsilon");
  c.kappa = s.real("kappa");
  c.f_alpha = s.real("f_alpha");
  if (!(c.t_r >= 0 && c.t_r < 1)) throw InputError(s.where(), "mmg_rudder: t_R must lie in [0, 1)");
  if (!(c.epsilon > 0) || !(c.f_alpha > 0) || !(c.kappa >= 0 && c.kappa <= 1))
    throw InputError(s.where(), "mmg_rudder: epsilon, f_alpha must be > 0 and kappa in [0, 1]");
  if (!(c.gamma_pos >= 0) || !(c.gamma_neg >= 0))
    throw InputError(s.where(), "mmg_rudder: gamma_R_pos and gamma_R_neg must be >= 0");
  return c;
}

namespace {
const ComponentRegistrar kHull("mmg_hull", [](const io::XmlSection& s, const ShipModel& m) {
  return std::unique_ptr<ForceComponent>(
      std::make_unique<MmgHull>(read_mmg_hull(s), m.particulars));
});
}  // namespace

namespace {
const ComponentRegistrar kPropeller("mmg_propeller", [](const io::XmlSection& s,
                                                        const ShipModel& m) {
  const std::size_t k = detail::index_attribute(s, "propeller", m.propellers.size());
  // The pitch of a CPP shifts the advance angle at which the design propeller is read
  // (docs/tabular_model.md); K_T(J) = k0 + k1 J + k2 J^2 holds in the first quadrant only.
  if (m.propellers[k].is_cpp())
    throw InputError(s.where(), "propeller " + std::to_string(m.propellers[k].id) +
                                    " has pitch_control cpp: controllable pitch needs a "
                                    "tabular_propeller (four-quadrant C_T* over the advance "
                                    "angle); the mmg_propeller K_T(J) polynomial is a "
                                    "first-quadrant fit that a pitch change leaves");
  return std::unique_ptr<ForceComponent>(
      std::make_unique<MmgPropeller>(read_mmg_propeller(s), m, k));
});
}  // namespace

namespace {
const ComponentRegistrar kRudder("mmg_rudder", [](const io::XmlSection& s, const ShipModel& m) {
  const std::size_t r = detail::index_attribute(s, "rudder", m.rudders.size());
  const std::size_t p = detail::index_attribute(s, "propeller", m.propellers.size());
  // The rudder reads the propeller's thrust and inflow from the scratch, so the propeller
  // component must be evaluated first (components run in file order).
  const std::string prop = "propeller" + std::to_string(m.propellers[p].id);
  if (!m.find_component(prop))
    throw InputError(s.where(), "mmg_rudder uses propeller " + std::to_string(m.propellers[p].id) +
                                    ", but no '" + prop +
                                    "' component is listed before it in the ship file");
  return std::unique_ptr<ForceComponent>(std::make_unique<MmgRudder>(read_mmg_rudder(s), m, r, p));
});
}  // namespace

}  // namespace ftsim
