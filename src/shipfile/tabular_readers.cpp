// Readers of the tabular components (thesis 3.2.3; docs/tabular_model.md): tabular_hull,
// tabular_propeller, tabular_rudder.
#include <cmath>

#include "ftsim/core/units.hpp"
#include "ftsim/shipfile/component_readers.hpp"
#include "ftsim/shipfile/depth_table_reader.hpp"
#include "ftsim/shipfile/ship_loader.hpp"

namespace ftsim {

namespace {

constexpr const char* kDofNames[6] = {"X", "Y", "Z", "K", "M", "N"};
constexpr const char* kAngleNames[3] = {"beta", "gamma", "chi"};

/// A table of coefficients vs T/h: its "T/h" column and the named ones (absent -> empty).
template <std::size_t N>
void read_coefficients(const io::XmlSection& sec, const char* table,
                       const std::array<std::string_view, N>& names,
                       std::array<math::Table1D, N>& out) {
  const io::XmlTable* t = sec.find_table(table);
  if (!t) return;
  math::Axis th;
  th.name = std::string(table) + ":T/h";
  th.breakpoints = t->column("T/h", "-");
  bool any = false;
  for (std::size_t i = 0; i < N; ++i) {
    const std::string n(names[i]);
    if (!t->find_col(n)) continue;
    out[i] = math::Table1D(th, t->column(n, "-"), t->where());
    any = true;
  }
  // An unknown column is left unread: io::check_consumed names it (with "did you mean").
  if (!any) throw InputError(t->where(), std::string("table '") + table + "' has no coefficient");
}

}  // namespace

std::unique_ptr<TabularHull> read_tabular_hull(const io::XmlSection& sec, const ShipModel& m) {
  auto h = std::make_unique<TabularHull>();
  DepthTableSpec spec;
  spec.second = {{"eps", "rad", "deg", true}, {"Fn_h", "-", "-", false}};
  const DepthTableSpec speed_spec{"-", "-", false, {}};
  int found = 0;
  for (int d = 0; d < 6; ++d)
    for (int a = 0; a < 3; ++a) {
      const std::string n = std::string(kDofNames[d]) + "_" + kAngleNames[a];
      h->tables[d][a] = read_depth_table(sec, n, spec);
      found += h->tables[d][a].empty() ? 0 : 1;
      h->speed_factor[d][a] = read_depth_table(sec, n + "_speed_factor", speed_spec);
      if (!h->speed_factor[d][a].empty() && h->tables[d][a].empty())
        throw InputError(sec.find_table(n + "_speed_factor")->where(),
                         "speed factor for table '" + n + "', which is not given");
      if (h->tables[d][a].second() == "eps" && m.propellers.empty())
        throw InputError(sec.find_table(n)->where(),
                         "table '" + n +
                             "' takes the propeller loading angle eps but the ship has no "
                             "propeller");
    }
  if (found == 0) throw InputError(sec.where(), "tabular hull has no coefficient tables");
  for (const auto& t : sec.tables) {
    bool known = t.name == "added_mass" || t.name == "damping" || t.name == "retardation" ||
                 t.name == "retardation_kernel";
    for (int d = 0; d < 6 && !known; ++d)
      for (int a = 0; a < 3; ++a) {
        const std::string n = std::string(kDofNames[d]) + "_" + kAngleNames[a];
        if (t.name == n || t.name == n + "_speed_factor") known = true;
      }
    if (!known) throw InputError(t.where(), "unknown table '" + t.name + "' in tabular hull");
  }
  read_coefficients(sec, "added_mass", TabularHull::kAddedMassNames, h->added_mass);
  read_coefficients(sec, "damping", TabularHull::kDampingNames, h->damping);
  read_coefficients(sec, "retardation", TabularHull::kRetardationNames, h->retardation);
  if (const io::XmlTable* k = sec.find_table("retardation_kernel")) {
    if (!h->has_acceleration_forces())
      throw InputError(k->where(), "retardation_kernel without a retardation table");
    math::Axis s;
    s.name = "retardation_kernel:t";
    s.breakpoints = k->column("t", "s", "s");
    const std::vector<double> kv = k->column("k", "1/s", "1/s");
    if (s.breakpoints.size() < 2 || s.breakpoints.front() != 0.0)
      throw InputError(k->where(), "retardation_kernel: the lag t must start at 0 s (>= 2 rows)");
    double integral = 0.0;
    for (std::size_t i = 1; i < kv.size(); ++i)
      integral += 0.5 * (kv[i] + kv[i - 1]) * (s.breakpoints[i] - s.breakpoints[i - 1]);
    if (std::abs(integral - 1.0) > 0.01)
      throw InputError(k->where(), "retardation_kernel: the integral of k over t is " +
                                       std::to_string(integral) +
                                       ", must be 1 (the coefficients give the size, the kernel "
                                       "the time shape)");
    h->retardation_kernel = math::Table1D(s, kv, k->where());
  }
  return h;
}

namespace {
const ComponentRegistrar kHull("tabular_hull", [](const io::XmlSection& s, const ShipModel& m) {
  return std::unique_ptr<ForceComponent>(read_tabular_hull(s, m));
});
}  // namespace

std::unique_ptr<TabularPropeller> read_tabular_propeller(const io::XmlSection& sec,
                                                         const ShipModel& m) {
  auto p = std::make_unique<TabularPropeller>();
  const auto id = sec.attribute("propeller");
  if (!id) throw InputError(sec.where(), "tabular_propeller needs a propeller=\"<id>\" attribute");
  const long k = io::parse_integer(*id, sec.where());
  if (k < 1 || k > static_cast<long>(m.propellers.size()))
    throw InputError(sec.where(), "propeller " + *id + " is not defined in the ship");
  p->index = static_cast<int>(k - 1);
  p->ct_star = read_depth_table(sec, "CT_star", {}, true);
  p->thrust_deduction = read_depth_table(sec, "thrust_deduction", {}, true);
  if (sec.has("w")) {
    const double w0 = sec.real("w", "-");
    math::Axis one{{0.0}, math::EdgePolicy::Clamp, 0, "w"};
    p->wake = DepthTable(math::Table2D(one, one, {{w0}}, sec.where()));
    p->wake_constant = true;
  } else {
    p->wake = read_depth_table(sec, "wake", {}, true);
  }
  if (m.propellers[static_cast<std::size_t>(p->index)].is_cpp() &&
      sec.find_table("induced_added_mass"))
    throw InputError(sec.find_table("induced_added_mass")->where(),
                     "induced_added_mass scales with |n/n_max| (3.72)-(3.76), which a "
                     "controllable-pitch propeller at constant shaft rate does not vary: not "
                     "modelled for pitch_control cpp");
  p->xi1 = sec.real_or("xi1", 0.0);
  p->xi3 = sec.real_or("xi3", 0.0);
  p->xi4 = sec.real_or("xi4", 0.0);
  // Propeller-induced hull forces (3.72)-(3.76), all optional.
  static const char* dofs[5] = {"Y", "Z", "K", "M", "N"};
  static const char* angles[2] = {"beta", "gamma"};
  DepthTableSpec spec;
  spec.second = {{"eps", "rad", "deg", true}};
  bool any_y = false, any_z = false;
  for (int d = 0; d < 5; ++d)
    for (int a = 0; a < 2; ++a) {
      p->induced[d][a] = read_depth_table(sec, std::string(dofs[d]) + "_PT_" + angles[a], spec);
      if (p->induced[d][a].empty()) continue;
      if (d == 0) any_y = true;
      if (d == 1) any_z = true;
    }
  if (any_y) p->k1 = sec.real("K1", "-");
  if (any_z) p->k3 = sec.real("K3", "-");
  if (const io::XmlTable* t = sec.find_table("propeller_oscillation")) {
    static const char* cols[11] = {"omega", "Y_PTA", "Z_PTA", "K_PTA", "M_PTA", "N_PTA",
                                   "phi_Y", "phi_Z", "phi_K", "phi_M", "phi_N"};
    math::Axis e;
    e.name = "propeller_oscillation:eps";
    e.breakpoints = t->column("eps", "rad", "deg");
    e.edge = math::EdgePolicy::Periodic;
    e.period = 2.0 * units::pi;
    const bool wrap =
        e.breakpoints.size() > 1 && e.breakpoints.back() - e.breakpoints.front() >= e.period - 1e-9;
    if (wrap) e.breakpoints.pop_back();
    for (int c = 0; c < 11; ++c) {
      if (!t->find_col(cols[c])) {
        if (c == 0) throw InputError(t->where(), "propeller_oscillation needs the column omega");
        continue;
      }
      std::vector<double> v = t->column(cols[c],
                                        c == 0  ? "rad/s"
                                        : c < 6 ? "-"
                                                : "rad",
                                        c == 0  ? "rad/s"
                                        : c < 6 ? "-"
                                                : "deg");
      if (wrap) v.pop_back();
      p->oscillation[static_cast<std::size_t>(c)] = math::Table1D(e, v, t->where());
    }
    p->k2 = sec.real("K2", "-");
  }
  if (const io::XmlTable* t = sec.find_table("induced_added_mass")) {
    static const char* cols[6] = {"Y_vdot_n", "Y_rdot_n", "K_vdot_n",
                                  "K_rdot_n", "N_vdot_n", "N_rdot_n"};
    math::Axis th;
    th.name = "induced_added_mass:T/h";
    th.breakpoints = t->column("T/h", "-");
    for (int c = 0; c < 6; ++c)
      if (t->find_col(cols[c]))
        p->induced_added_mass[static_cast<std::size_t>(c)] =
            math::Table1D(th, t->column(cols[c], "-"), t->where());
  }
  return p;
}

namespace {
const ComponentRegistrar kPropeller("tabular_propeller", [](const io::XmlSection& s,
                                                            const ShipModel& m) {
  return std::unique_ptr<ForceComponent>(read_tabular_propeller(s, m));
});
}  // namespace

std::unique_ptr<TabularRudder> read_tabular_rudder(const io::XmlSection& sec, const ShipModel& m) {
  auto r = std::make_unique<TabularRudder>();
  const auto id = sec.attribute("rudder");
  if (!id) throw InputError(sec.where(), "tabular_rudder needs a rudder=\"<id>\" attribute");
  const long k = io::parse_integer(*id, sec.where());
  if (k < 1 || k > static_cast<long>(m.rudders.size()))
    throw InputError(sec.where(), "rudder " + *id + " is not defined in the ship");
  r->index = static_cast<int>(k - 1);
  if (const auto pid = sec.attribute("propeller")) {
    const long kp = io::parse_integer(*pid, sec.where());
    if (kp < 1 || kp > static_cast<long>(m.propellers.size()))
      throw InputError(sec.where(), "propeller " + *pid + " is not defined in the ship");
    r->propeller = static_cast<int>(kp - 1);
  }
  r->c_n = read_depth_table(sec, "C_N", {}, true);
  auto depth_coeff = [&](const char* name) {
    if (const io::XmlTable* t = sec.find_table(std::string(name) + "_depth")) {
      math::Axis th;
      th.name = std::string(name) + ":T/h";
      th.breakpoints = t->column("T/h", "-");
      return math::Table1D(th, t->column(name, "-"), t->where());
    }
    return math::Table1D({{0.0}, math::EdgePolicy::Clamp, 0, name}, {sec.real(name, "-")},
                         sec.where());
  };
  r->a_h = depth_coeff("a_H");
  r->x_h = depth_coeff("x_H");
  r->z_h = sec.real_or("z_H", 0.0, "m");
  // t_R: the MMG factor (1 - t_R) on the normal-force part of X_R, only where the file asks
  // for it; without it X_R = F_X as in thesis (3.77).
  r->t_r = sec.real_or("t_R", 0.0, "-");
  r->c_d = read_depth_table(sec, "C_D");
  r->z_hx = sec.real_or("z_HX", m.rudders[static_cast<std::size_t>(r->index)].z, "m");
  r->eps_r = sec.real("epsilon", "-");
  r->kappa = sec.real("kappa", "-");
  r->gamma_plus = sec.real("gamma_R_plus", "-");
  r->gamma_minus = sec.real("gamma_R_minus", "-");
  r->l_r = sec.real("l_R", "-");
  return r;
}

namespace {
const ComponentRegistrar kRudder("tabular_rudder", [](const io::XmlSection& s, const ShipModel& m) {
  return std::unique_ptr<ForceComponent>(read_tabular_rudder(s, m));
});
}  // namespace

}  // namespace ftsim
