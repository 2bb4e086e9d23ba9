#pragma once
// Rudder of the tabular model, thesis (3.77)-(3.82), with a documented inflow model
// (the MMG structure of Yasukawa & Yoshimura 2015, written with the actual propeller thrust):
//   slipstream   u_inf = sqrt(u_P^2 + 8 T_P / (rho pi D^2))       (momentum theory)
//   axial inflow u_R = eps_R sqrt(eta (u_P + kappa (u_inf - u_P))^2 + (1 - eta) u_P^2),
//                eta = D_P / H_R, eps_R = (1 - w_R)/(1 - w_P)
//   lateral      v_R = -gamma_R (v + l_R r) = U gamma_R beta_R  (flow straightening;
//                gamma_R differs with the sign of beta_R = beta - l'_R r')
//   angle        alpha_R = delta - atan2(v_R, u_R),  U_R^2 = u_R^2 + v_R^2
//   normal force F_N = 1/2 rho A_R U_R^2 C_N(alpha_R)   (C_N over the four quadrants)
//   drag (optional table C_D) D = 1/2 rho A_R U_R^2 C_D(alpha_R), along the inflow
//   F_X = -F_N sin(delta) - D u_R / U_R,  F_Y = -F_N cos(delta) - D v_R / U_R
//   X_R = F_X                                                                 (3.77)
//     (the MMG form -(1 - t_R) F_N sin(delta) - D u_R/U_R only when the file gives t_R)
//   Y_R = (1 + a_H) F_Y                                                       (3.78)
//   K_R = -(z_R + a_H z_H) F_Y                                                (3.80)
//   M_R = z_HX X_R  (z_HX default z_R)                                        (3.81)
//   N_R = (x_R + a_H x_H) F_Y - y_R X_R                                       (3.82)
// delta > 0 is starboard helm (turns the ship to starboard). Interaction coefficients a_H, x_H
// may depend on T/h.
#include "ftsim/model/depth_table.hpp"
#include "ftsim/model/ship_model.hpp"

namespace ftsim {

class TabularRudder : public ForceComponent {
 public:
  std::string_view name() const override { return name_; }
  void bind(const ShipModel& m) override;
  Vec6 forces(const ForceInput& in, ForceScratch& scratch) const override;
  int stage() const override { return 2; }
  std::vector<std::string> term_names() const override {
    return c_d.empty() ? std::vector<std::string>{} : std::vector<std::string>{"lift", "drag"};
  }
  double max_t_over_h() const override;

  int index = 0;           // rudder index
  int propeller = -1;      // index of the propeller in front of it (-1: none)
  DepthTable c_n;          // C_N(alpha, T/h)
  math::Table1D a_h, x_h;  // vs T/h; x_H in units of L_pp
  double z_h = 0;          // m, below the origin
  double t_r = 0;          // MMG factor t_R (0 unless the file gives t_R: thesis 3.77)
  DepthTable c_d;          // C_D(alpha, T/h), optional (empty: no drag)
  double z_hx = 0;         // m, lever of X_R in pitch (3.81)
  double eps_r = 1;        // (1 - w_R)/(1 - w_P)
  double kappa = 0.5;
  double gamma_plus = 0.5, gamma_minus = 0.5;  // gamma_R for beta_R > 0 / beta_R < 0
  double l_r = -1;  // l_R in units of L_pp (effective longitudinal position for v_R)

 private:
  std::string name_ = "rudder";
  RudderSpec spec_;
  double lpp_ = 0, draft_ = 0, diameter_ = 0;
  // C_N a one-argument table (its alpha and T/h brackets located once), and the tables
  // located with them (bind(): the same axes).
  AxisRef alpha_axis_, th_axis_;  // C_N's axes, the ship's axis ids (bind)
  bool cn_one_arg_ = false, cd_shares_ = false, ah_shares_th_ = false, xh_shares_th_ = false;
};

}  // namespace ftsim
