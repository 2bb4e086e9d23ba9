#pragma once
// Tabular hull forces of the 6-DOF shallow-water model, thesis (3.57)-(3.67)
// (Delefortrie et al. 2016): coefficients X'..N' as tabular functions of the hydrodynamic angles
//   beta = atan(-v/u), gamma = atan(r L/2 / u), chi = atan(r L/2 / v)      thesis (3.63)-(3.65)
// over the four quadrants, each given at several depths and interpolated in T/h.
//   X_H = 1/2 rho L T [(u^2+v^2) X'(beta) + (u^2+(rL/2)^2) X'(gamma) + (v^2+(rL/2)^2) X'(chi)]
//   Y_H likewise; N_H with L^2 T; K_H with L T^2; Z_H, M_H with the Tuck term
//   Z = Delta Tuh Z'(beta) + ..., M = Delta L Tuh M'(beta) + ...,  Tuh = Fr_h^2 / sqrt(1-Fr_h^2).
// A table may take a second argument: the propeller loading angle "eps" (eps* of the ship's
// main propellers, circular mean) or the depth Froude number "Fn_h" = U / sqrt(g h); and each table
// may be scaled by a speed factor <table>_speed_factor(Fn_h, T/h) (speed effects in shallow
// water, docs/tabular_model.md).
// Linear damping and coupling of (3.59)-(3.61): K_p p + K_up u p, Z_w w + Z_q q, M_w w + M_q q
// (table "damping" vs T/h, nondimensional on 1/2 rho L^n sqrt(g L), K_up on 1/2 rho L^4).
// Hydrodynamic inertia (added mass) X_udot, X_qdot, Y_vdot, ..., M_udot (nondimensional, primes
// on 1/2 rho L^3, L^4, L^5) as functions of T/h. Retardation (3.52)-(3.53), optional:
//   Z_ret = Z_udot u_dot + Z_vdot |v_dot| + Z_rdot |r_dot|,  M_ret = M_vdot |v_dot| + M_rdot
//   |r_dot|
// instantaneous or through a kernel table. Hydrostatic restoring is the hydrostatics component's
// job; the heave/roll/pitch added mass and damping are given by exactly one of the two (load
// check). Velocities are relative to the water. See docs/tabular_model.md.
#include <array>
#include <string_view>

#include "ftsim/model/depth_table.hpp"
#include "ftsim/model/ship_model.hpp"

namespace ftsim {

/// Hydrodynamic angles of thesis (3.63)-(3.65), four-quadrant (atan2), in (-pi, pi].
struct HydroAngles {
  double beta, gamma, chi;
};
HydroAngles hydrodynamic_angles(double u, double v, double r, double lpp);

/// Tuck parameter Fr_h^2 / sqrt(1 - Fr_h^2) (Tuck 1966). The thesis text (3.66) prints Fr_h
/// without the square: a PDF-extraction slip (Tuck's sinkage is proportional to Fr_h^2 at low
/// speed). Fr_h is capped at 0.95 (transcritical flow is outside the model).
double tuck_parameter(double speed, double depth, double g);

/// Depth Froude number Fn_h = speed / sqrt(g h) (0 in deep water), thesis (3.67).
double depth_froude(double speed, double depth, double g);

class TabularHull : public ForceComponent {
 public:
  enum Angle { kBeta = 0, kGamma = 1, kChi = 2 };
  /// Added-mass coefficient names in the order of `added_mass` (all nondimensional).
  static constexpr std::array<std::string_view, 16> kAddedMassNames = {
      "X_udot", "Y_vdot", "Y_rdot", "Y_pdot", "N_vdot", "N_rdot", "N_pdot", "K_vdot",
      "K_pdot", "K_rdot", "Z_wdot", "Z_qdot", "M_wdot", "M_qdot", "X_qdot", "M_udot"};
  /// Linear damping / coupling coefficients of table "damping", thesis (3.59)-(3.61).
  static constexpr std::array<std::string_view, 6> kDampingNames = {"K_p", "K_up", "Z_w",
                                                                    "Z_q", "M_w",  "M_q"};
  /// Retardation coefficients of table "retardation", thesis (3.52)-(3.53).
  static constexpr std::array<std::string_view, 5> kRetardationNames = {
      "Z_udot", "Z_vdot", "Z_rdot", "M_vdot", "M_rdot"};

  TabularHull() = default;
  std::string_view name() const override { return "hull"; }
  void bind(const ShipModel& m) override;
  void add_mass(const ForceInput& in, Mat6& mass) const override;
  Vec6 forces(const ForceInput& in, ForceScratch& scratch) const override;
  double max_t_over_h() const override;
  /// A hull whose tables take the propeller loading reads it from the propellers: after them.
  int stage() const override { return uses_eps_ ? 2 : 1; }
  std::vector<std::string> term_names() const override;
  unsigned provides() const override;
  bool has_acceleration_forces() const override;
  Vec6 acceleration_forces(const ForceInput& in, const Vec6& nu_r_dot) const override;
  const math::Table1D* acceleration_kernel() const override {
    return retardation_kernel.empty() ? nullptr : &retardation_kernel;
  }
  int acceleration_term() const override { return term_index_[4]; }

  /// tables[dof][angle]; empty tables evaluate to 0.
  std::array<std::array<DepthTable, 3>, 6> tables;
  /// speed_factor[dof][angle](Fn_h, T/h) multiplies tables[dof][angle] (empty: 1).
  std::array<std::array<DepthTable, 3>, 6> speed_factor;
  /// Nondimensional added-mass coefficients vs T/h (Table1D over T/h), kAddedMassNames order.
  std::array<math::Table1D, 16> added_mass;
  /// kDampingNames order, vs T/h (empty: 0).
  std::array<math::Table1D, 6> damping;
  /// kRetardationNames order, vs T/h (empty: 0); kernel k(s) in 1/s (empty: instantaneous).
  std::array<math::Table1D, 5> retardation;
  math::Table1D retardation_kernel;

  double t_over_h(const EnvironmentSample& env) const;

 private:
  double lpp_ = 0, draft_ = 0, volume_ = 0, lpp3_ = 0;
  bool uses_eps_ = false, has_damping_ = false;
  std::vector<int> main_props_;  // indices of the main propellers (eps is their mean)
  // Shared brackets (bind()): each angle is located once, on the axis of the first table of that
  // angle, and T/h once; tables whose axis equals the shared one reuse the bracket.
  std::array<int, 3> angle_ref_{-1, -1, -1};
  int th_ref_dof_ = -1, th_ref_angle_ = -1;
  std::array<std::array<bool, 3>, 6> shares_angle_{}, shares_th_{};
  // Speed factors located with the first one's Fn_h and T/h brackets (the same axes).
  int sf_ref_dof_ = -1, sf_ref_angle_ = -1;
  std::array<std::array<bool, 3>, 6> sf_shares_{};
  // The added-mass tables: T/h located once on the first one's axis, reused where equal.
  int am_ref_ = -1;
  std::array<bool, 16> am_shares_{};
  // The ship's axis ids of the shared axes (ShipModel::axis_ref): angles, T/h, speed factor.
  std::array<AxisRef, 3> angle_axis_{};
  AxisRef th_axis_, sf_fn_axis_, sf_th_axis_;
  // Output terms "beta", "gamma", "chi", "damping", "retardation": index in term_names() or -1.
  std::array<int, 5> term_index_{-1, -1, -1, -1, -1};
};

/// Circular mean of the advance angles eps* of the propellers `props` (0 without).
double mean_advance_angle(const ForceScratch& scratch, const std::vector<int>& props);

}  // namespace ftsim
