#pragma once
// The MMG standard method for ship manoeuvring (Yasukawa & Yoshimura 2015, "Introduction of MMG
// standard method for ship manoeuvring predictions", J Mar Sci Technol 20:37-52; "Y&Y" below),
// as three force components of the 6-DOF model: hull (mmg_hull), propeller (mmg_propeller) and
// rudder (mmg_rudder). The MMG model is 3-DOF (surge, sway, yaw); heave, roll and pitch come from
// the `hydrostatics` component (hydrostatics.hpp).
//
// Frames and signs: the body origin is midship (Y&Y's midship coordinate system), x forward,
// y starboard, z down; r > 0 turns to starboard. Y&Y's rudder angle delta is positive for a
// starboard turn, which is also ftsim's internal convention: no sign change is needed (verified
// in tests/unit/test_mmg_components.cpp).
//
// Nondimensionalisation (Y&Y eq. 6): forces by 0.5 rho L d U^2, moments by 0.5 rho L^2 d U^2,
// masses by 0.5 rho L^2 d, J_z by 0.5 rho L^4 d; v' = v/U, r' = r L/U with U = sqrt(u^2 + v^2)
// of the velocity through the water (nu_r). The components evaluate U^2 * X'(v', r') in a form
// that stays finite as U -> 0 (see mmg_hull.cpp).
#include <memory>

#include "ftsim/model/ship_model.hpp"

namespace ftsim {

/// Hull coefficients of Y&Y eq. (7)-(9) plus the added masses (eq. 4) and a roll lever.
struct MmgHullCoefficients {
  double r0 = 0;  // R'_0 (X'_0 = -R'_0), straight-running resistance
  double xvv = 0, xvr = 0, xrr = 0, xvvvv = 0;
  double yv = 0, yr = 0, yvvv = 0, yvvr = 0, yvrr = 0, yrrr = 0;
  double nv = 0, nr = 0, nvvv = 0, nvvr = 0, nvrr = 0, nrrr = 0;
  double mx = 0, my = 0, jz = 0;  // m'_x, m'_y (by 0.5 rho L^2 d), J'_z (by 0.5 rho L^4 d)
  /// Depth below the origin (m, z down) at which the hull side force acts, for the roll moment
  /// K_H = -z_H Y_H. Not part of Y&Y (3-DOF); 0 gives no roll moment.
  double z_h = 0;
};

/// Propeller coefficients, Y&Y eq. (10)-(16).
struct MmgPropellerCoefficients {
  double t_p = 0;                 // thrust deduction factor t_P
  double w_p0 = 0;                // wake fraction in straight running w_P0
  double k0 = 0, k1 = 0, k2 = 0;  // open-water K_T(J) = k0 + k1 J + k2 J^2
  double c1 = 0;                  // wake change in manoeuvring, Y&Y eq. (16)
  double c2_pos = 0, c2_neg = 0;  // C_2 for beta_P > 0 and beta_P < 0
};

/// Rudder coefficients, Y&Y eq. (17)-(25).
struct MmgRudderCoefficients {
  double t_r = 0;  // steering resistance deduction factor t_R
  double a_h = 0;  // rudder force increase factor a_H
  double x_h = 0;  // x'_H: position of the additional lateral force (fraction of L)
  double gamma_pos = 0, gamma_neg = 0;  // flow straightening gamma_R for beta_R > 0 / < 0
  double l_r = 0;      // l'_R: effective longitudinal position of the rudder (fraction of L)
  double epsilon = 0;  // (1 - w_R) / (1 - w_P)
  double kappa = 0;    // propeller slipstream constant
  double f_alpha = 0;  // rudder lift gradient coefficient
};

/// Speed below which v' and r' are evaluated with a floor, U_min = kMmgSpeedFloor sqrt(g L):
/// the forces are then q U^2 f(v/U_min, rL/U_min), finite and -> 0 as U -> 0 (Froude-similar).
inline constexpr double kMmgSpeedFloor = 1e-3;

class MmgHull : public ForceComponent {
 public:
  MmgHull(MmgHullCoefficients c, const Particulars& p);
  std::string_view name() const override { return "hull"; }
  void add_mass(const ForceInput& in, Mat6& mass) const override;
  Vec6 forces(const ForceInput& in, ForceScratch& scratch) const override;
  const MmgHullCoefficients& coefficients() const { return c_; }

 private:
  MmgHullCoefficients c_;
  double lpp_, draft_, rho_design_, u_floor_;
};

class MmgPropeller : public ForceComponent {
 public:
  /// index: 0-based propeller number in the model.
  MmgPropeller(MmgPropellerCoefficients c, const ShipModel& m, std::size_t index);
  std::string_view name() const override { return name_; }
  Vec6 forces(const ForceInput& in, ForceScratch& scratch) const override;
  int stage() const override { return 0; }
  /// Effective wake 1 - w_P for the geometric inflow angle beta_P (Y&Y eq. 16).
  double one_minus_wake(double beta_p) const;
  /// Open-water thrust (N) at rate n (1/s) and axial inflow u_p (m/s); four-quadrant fallback.
  double thrust(double n, double u_p, double rho) const;
  const MmgPropellerCoefficients& coefficients() const { return c_; }

 private:
  MmgPropellerCoefficients c_;
  PropellerSpec spec_;
  std::size_t index_;
  std::string name_;
  double lpp_, u_floor_;
};

class MmgRudder : public ForceComponent {
 public:
  /// rudder / propeller: 0-based indices of the rudder and of the propeller in front of it.
  MmgRudder(MmgRudderCoefficients c, const ShipModel& m, std::size_t rudder, std::size_t propeller);
  std::string_view name() const override { return name_; }
  Vec6 forces(const ForceInput& in, ForceScratch& scratch) const override;
  int stage() const override { return 2; }
  /// Normal force F_N (N) and the effective inflow (u_R, v_R) for a given state; exposed for tests.
  struct Inflow {
    double u_r = 0, v_r = 0, alpha_r = 0, f_n = 0;
  };
  Inflow inflow(const ForceInput& in, const ForceScratch& scratch) const;
  const MmgRudderCoefficients& coefficients() const { return c_; }

 private:
  MmgRudderCoefficients c_;
  RudderSpec spec_;
  std::size_t rudder_, propeller_;
  std::string name_;
  double lpp_, eta_, prop_diameter_;
};

}  // namespace ftsim
