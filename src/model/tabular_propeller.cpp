#include "ftsim/model/tabular_propeller.hpp"

#include <algorithm>
#include <cmath>

#include "ftsim/core/units.hpp"
#include "ftsim/model/ship_loader.hpp"

namespace ftsim {

void TabularPropeller::bind(const ShipModel& m) {
  spec_ = m.propellers.at(static_cast<std::size_t>(index));
  name_ = "propeller" + std::to_string(spec_.id);
  lpp_ = m.particulars.lpp;
  draft_ = m.particulars.draft;
  const bool all = !ct_star.empty() && !thrust_deduction.empty() && !wake.empty();
  const auto& ct = ct_star.table();
  wake_shares_th_ = all && math::same_axis(wake.table().y_axis(), ct.y_axis());
  td_shares_th_ = all && math::same_axis(thrust_deduction.table().y_axis(), ct.y_axis());
  td_shares_eps_ = all && math::same_axis(thrust_deduction.table().x_axis(), ct.x_axis());
}

double TabularPropeller::thrust(double u_p, double n, double th, double rho, double* eps) const {
  const double D = spec_.diameter;
  const double vt = 0.7 * units::pi * n * D;  // blade section speed at 0.7 R
  const double e = std::atan2(u_p, vt);       // eps* in (-pi, pi]
  if (eps) *eps = e;
  const double vr2 = u_p * u_p + vt * vt;
  return ct_star(e, th) * 0.5 * rho * vr2 * 0.25 * units::pi * D * D;
}

double TabularPropeller::max_t_over_h() const {
  return std::min({ct_star.max_t_over_h(), thrust_deduction.max_t_over_h(), wake.max_t_over_h()});
}

Vec6 TabularPropeller::forces(const ForceInput& in, ForceScratch& scratch) const {
  const auto& env = *in.env;
  const double th = std::isfinite(env.depth) && env.depth > 0 ? draft_ / env.depth : 0.0;
  const double u = in.nu_r[kSurge], v = in.nu_r[kSway], r = in.nu_r[kYaw];
  const double n = in.act->rps[static_cast<std::size_t>(index)];
  const double beta_p = std::atan2(-(v + spec_.x * r), u);
  // (each table value as DepthTable::operator() gives it: at(bracket_x, bracket_y) is exact)
  const bool shared = wake_shares_th_ || td_shares_th_ || td_shares_eps_;
  const math::Bracket b_th = shared ? ct_star.table().bracket_y(th) : math::Bracket{};
  const double w =
      wake_shares_th_ ? wake.table().at(wake.table().bracket_x(beta_p), b_th) : wake(beta_p, th);
  const double u_p = (u - spec_.y * r) * (1.0 - w);
  double eps = 0.0;
  math::Bracket b_eps;
  double T = 0.0;
  if (shared) {  // thrust() with the located brackets
    const double D = spec_.diameter;
    const double vt7 = 0.7 * units::pi * n * D;
    eps = std::atan2(u_p, vt7);
    b_eps = ct_star.table().bracket_x(eps);
    const double vr2 = u_p * u_p + vt7 * vt7;
    T = ct_star.table().at(b_eps, b_th) * 0.5 * env.rho * vr2 * 0.25 * units::pi * D * D;
  } else {
    T = thrust(u_p, n, th, env.rho, &eps);
  }
  // Thrust deduction, thesis (3.69): quadrant of eps* (1: [0, 90), 2: [90, 180], 3, 4 negative).
  const double vt = std::abs(0.7 * units::pi * n * spec_.diameter);
  const double phi_star = std::atan2(std::abs(v), vt);  // (3.70)
  const math::Table2D& td = thrust_deduction.table();
  double t = td_shares_th_ || td_shares_eps_ ? td.at(td_shares_eps_ ? b_eps : td.bracket_x(eps),
                                                     td_shares_th_ ? b_th : td.bracket_y(th))
                                             : thrust_deduction(eps, th);
  const double deg90 = 0.5 * units::pi;
  if (eps >= 0 && eps < deg90)
    t += phi_star * xi1;
  else if (eps < -deg90)
    t += phi_star * xi3;
  else if (eps < 0)
    t += phi_star * xi4;
  const double X = (1.0 - t) * T;  // (3.68)
  const std::size_t i = static_cast<std::size_t>(index);
  scratch.thrust[i] = T;
  scratch.advance_angle[i] = eps;
  scratch.inflow_speed[i] = u_p;
  Vec6 f = Vec6::Zero();
  f[kSurge] = X;
  f[kPitch] = spec_.z * X;  // moment of the thrust about the origin: M = z_P X
  f[kYaw] = -spec_.y * X;   // off-centre thrust
  return f;
}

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
  } else {
    p->wake = read_depth_table(sec, "wake", {}, true);
  }
  p->xi1 = sec.real_or("xi1", 0.0);
  p->xi3 = sec.real_or("xi3", 0.0);
  p->xi4 = sec.real_or("xi4", 0.0);
  return p;
}

namespace {
const ComponentRegistrar kReg("tabular_propeller", [](const io::XmlSection& s, const ShipModel& m) {
  return std::unique_ptr<ForceComponent>(read_tabular_propeller(s, m));
});
}  // namespace

}  // namespace ftsim
