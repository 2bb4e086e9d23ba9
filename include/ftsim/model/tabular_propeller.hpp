#pragma once
// Four-quadrant propeller of the tabular model, thesis (3.68)-(3.71):
//   hydrodynamic advance angle  eps* = atan2(u_P, 0.7 pi n D),  u_P = (u - y_P r)(1 - w)
//   wake fraction w(beta_P, T/h), beta_P = atan2(-(v + x_P r), u) the drift angle at the propeller
//   (a constant w is a one-row table)
//   thrust  T_P = C_T*(eps*) 1/2 rho (u_P^2 + (0.7 pi n D)^2) pi D^2 / 4
//   X_P = (1 - t) T_P,  t = f(eps*) + q1 phi* xi1 + q3 phi* xi3 + q4 phi* xi4         (3.69)
//   phi* = atan(|v| / (0.7 pi n D)),  gamma* = atan(|r L/2| / (0.7 pi n D)) (3.70)-(3.71)
// (q_j = 1 in quadrant j of eps*). Quadrant 1: n > 0, u_P >= 0 (ahead); 2: n < 0, u_P > 0;
// 3: n < 0, u_P <= 0; 4: n > 0, u_P < 0. The thrust of an off-centre propeller also gives a yaw
// moment -y_P X_P. The propeller-induced side forces (3.72)-(3.76) are optional tables of
// (beta, eps*) not used by the shipped ships (documented in docs/tabular_model.md).
#include "ftsim/model/depth_table.hpp"
#include "ftsim/model/ship_model.hpp"

namespace ftsim {

class TabularPropeller : public ForceComponent {
 public:
  std::string_view name() const override { return name_; }
  void bind(const ShipModel& m) override;
  Vec6 forces(const ForceInput& in, ForceScratch& scratch) const override;
  int stage() const override { return 0; }
  double max_t_over_h() const override;

  int index = 0;                // 0-based propeller index in the model
  DepthTable ct_star;           // C_T*(eps*, T/h), periodic in eps*
  DepthTable thrust_deduction;  // f(eps*, T/h)
  DepthTable wake;              // w(beta_P, T/h)
  double xi1 = 0, xi3 = 0, xi4 = 0;

  /// Thrust and advance angle for inflow u_P and rate n (exposed for tests and tools).
  double thrust(double u_p, double n, double t_over_h, double rho, double* eps = nullptr) const;

 private:
  std::string name_ = "propeller";
  PropellerSpec spec_;
  double lpp_ = 0, draft_ = 0;
  // bind(): the tables share T/h (and C_T* and the thrust deduction eps*) with C_T*'s axes, so
  // each argument is located once per evaluation.
  bool wake_shares_th_ = false, td_shares_th_ = false, td_shares_eps_ = false;
};

std::unique_ptr<TabularPropeller> read_tabular_propeller(const io::XmlSection& sec,
                                                         const ShipModel& m);

}  // namespace ftsim
