#pragma once
// Tabular hull forces of the 6-DOF shallow-water model, thesis (3.57)-(3.67)
// (Delefortrie et al. 2016): coefficients X'..N' as tabular functions of the hydrodynamic angles
//   beta = atan(-v/u), gamma = atan(r L/2 / u), chi = atan(r L/2 / v)      thesis (3.63)-(3.65)
// over the four quadrants, each given at several depths and interpolated in T/h.
//   X_H = 1/2 rho L T [(u^2+v^2) X'(beta) + (u^2+(rL/2)^2) X'(gamma) + (v^2+(rL/2)^2) X'(chi)]
//   Y_H likewise; N_H with L^2 T; K_H with L T^2; Z_H, M_H with the Tuck term
//   Z = Delta Tuh Z'(beta) + ..., M = Delta L Tuh M'(beta) + ...,  Tuh = Fr_h^2 / sqrt(1-Fr_h^2).
// Hydrodynamic inertia (added mass) X_udot, Y_vdot, ... (nondimensional, primes on 1/2 rho L^3,
// L^4, L^5) as functions of T/h. Hydrostatic restoring and the heave/roll/pitch damping are the
// hydrostatics component's job. Velocities are
// relative to the water. See docs/tabular_model.md.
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

class TabularHull : public ForceComponent {
 public:
  enum Angle { kBeta = 0, kGamma = 1, kChi = 2 };
  /// Added-mass coefficient names in the order of `added_mass_` (all nondimensional).
  static constexpr std::array<std::string_view, 14> kAddedMassNames = {
      "X_udot", "Y_vdot", "Y_rdot", "Y_pdot", "N_vdot", "N_rdot", "N_pdot",
      "K_vdot", "K_pdot", "K_rdot", "Z_wdot", "Z_qdot", "M_wdot", "M_qdot"};

  TabularHull() = default;
  std::string_view name() const override { return "hull"; }
  void bind(const ShipModel& m) override;
  void add_mass(const ForceInput& in, Mat6& mass) const override;
  Vec6 forces(const ForceInput& in, ForceScratch& scratch) const override;
  double max_t_over_h() const override;

  /// tables_[dof][angle]; empty tables evaluate to 0.
  std::array<std::array<DepthTable, 3>, 6> tables;
  /// Nondimensional added-mass coefficients vs T/h (Table1D over T/h), kAddedMassNames order.
  std::array<math::Table1D, 14> added_mass;

  double t_over_h(const EnvironmentSample& env) const;

 private:
  double lpp_ = 0, draft_ = 0, volume_ = 0, lpp3_ = 0;
  // Shared brackets (bind()): each angle is located once, on the axis of the first table of that
  // angle, and T/h once; tables whose axis equals the shared one reuse the bracket.
  std::array<int, 3> angle_ref_{-1, -1, -1};
  int th_ref_dof_ = -1, th_ref_angle_ = -1;
  std::array<std::array<bool, 3>, 6> shares_angle_{}, shares_th_{};
  // The added-mass tables: T/h located once on the first one's axis, reused where equal.
  int am_ref_ = -1;
  std::array<bool, 14> am_shares_{};
};

std::unique_ptr<TabularHull> read_tabular_hull(const io::XmlSection& sec, const ShipModel& m);

}  // namespace ftsim
