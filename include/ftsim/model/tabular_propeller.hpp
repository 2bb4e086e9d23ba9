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
// moment -y_P X_P. The propeller-induced hull forces (3.72)-(3.76) are optional:
//   Y_P = |n/n_max| (Y_vdot_n v_dot + Y_rdot_n r_dot) + K1 T_P (Y_PT(beta, eps*) + Y_PT(gamma,
//   eps*))
//         + K2 T_P Y_PTA(eps*) cos(omega(eps*) t + phi_Y(eps*))
//   Z_P = K3 T_P (Z_PT(beta, eps*) + Z_PT(gamma, eps*)) + K2 T_P Z_PTA cos(...)
//   K_P = |n/n_max| (K_vdot_n v_dot + K_rdot_n r_dot) + T_M T_P (K_PT(beta) + K_PT(gamma)) + K2 T_M
//   T_P K_PTA cos M_P = L T_P (M_PT(beta) + M_PT(gamma)) + K2 L T_P M_PTA cos(...) N_P = |n/n_max|
//   (N_vdot_n v_dot + N_rdot_n r_dot) + L T_P (N_PT(beta) + N_PT(gamma)) + K2 L T_P N_PTA cos
// (tables Y_PT_beta, Y_PT_gamma, ... in (angle, eps, T/h); propeller_oscillation over eps;
// induced_added_mass vs T/h; docs/tabular_model.md). The shipped ships have none of them.
//
// Controllable pitch (propeller pitch_control cpp): the tables are those of the design pitch
// P/D_d; at pitch P/D every eps* table (C_T*, thrust deduction, induced forces) is read at the
// equivalent angle eps* + phi(P/D_d) - phi(P/D), phi(x) = atan(x / (0.7 pi)) the blade pitch
// angle at 0.7 R (same section angle of attack; an approximation, docs/tabular_model.md). The
// C_T* normalisation u_P^2 + (0.7 pi n D)^2 does not depend on the pitch. The eps* written to
// ForceScratch (the hull's loading argument) is the equivalent angle.
#include <array>
#include <limits>

#include "ftsim/model/depth_table.hpp"
#include "ftsim/model/ship_model.hpp"

namespace ftsim {

class TabularPropeller : public ForceComponent {
 public:
  std::string_view name() const override { return name_; }
  void bind(const ShipModel& m) override;
  Vec6 forces(const ForceInput& in, ForceScratch& scratch) const override;
  int stage() const override { return 0; }
  void add_mass(const ForceInput& in, Mat6& mass) const override;
  std::vector<std::string> term_names() const override {
    return induced_ ? std::vector<std::string>{"thrust", "hull"} : std::vector<std::string>{};
  }
  double max_t_over_h() const override;

  int index = 0;                // 0-based propeller index in the model
  DepthTable ct_star;           // C_T*(eps*, T/h), periodic in eps*
  DepthTable thrust_deduction;  // f(eps*, T/h)
  DepthTable wake;              // w(beta_P, T/h)
  bool wake_constant = false;   // given as one value `w`: valid at every depth
  double xi1 = 0, xi3 = 0, xi4 = 0;
  /// Propeller-induced hull forces (3.72)-(3.76): induced[dof][angle], dof Y, Z, K, M, N,
  /// angle beta, gamma (hull drift and yaw angles), second argument eps*.
  std::array<std::array<DepthTable, 2>, 5> induced;
  double k1 = 0, k2 = 0, k3 = 0;
  /// Over eps*: omega (rad/s), amplitudes Y_PTA..N_PTA, phases phi_Y..phi_N (rad); empty: none.
  std::array<math::Table1D, 11> oscillation;
  /// |n/n_max| added masses Y_vdot_n, Y_rdot_n, K_vdot_n, K_rdot_n, N_vdot_n, N_rdot_n vs T/h.
  std::array<math::Table1D, 6> induced_added_mass;
  bool has_induced() const;

  /// Thrust and advance angle (the equivalent one for a CPP) for inflow u_P, rate n and, for a
  /// controllable-pitch propeller, pitch ratio P/D (NaN: the design pitch). For tests and tools.
  double thrust(double u_p, double n, double t_over_h, double rho, double* eps = nullptr,
                double pitch_ratio = std::numeric_limits<double>::quiet_NaN()) const;

 private:
  std::string name_ = "propeller";
  PropellerSpec spec_;
  double lpp_ = 0, draft_ = 0;
  // bind(): the tables share T/h (and C_T* and the thrust deduction eps*) with C_T*'s axes, so
  // each argument is located once per evaluation.
  bool wake_shares_th_ = false, td_shares_th_ = false, td_shares_eps_ = false;
  AxisRef wake_beta_axis_, ct_eps_axis_, ct_th_axis_;  // the ship's axis ids (bind)
  bool induced_ = false, induced_mass_ = false;  // has_induced(), any induced added mass (bind)
  double phi_design_ = 0;                        // blade_pitch_angle(design P/D) (bind)
};

/// Blade pitch angle at 0.7 R: phi = atan((P/D) / (0.7 pi)).
double blade_pitch_angle(double pitch_ratio);
/// The advance angle at which a design-pitch table is read for a controllable-pitch propeller at
/// pitch ratio P/D and advance angle eps*: eps* + phi(P/D_design) - phi(P/D), in (-pi, pi].
double cpp_equivalent_advance_angle(double eps, double design_pitch_ratio, double pitch_ratio);

}  // namespace ftsim
