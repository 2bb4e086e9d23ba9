#pragma once
// Hydrostatic restoring in heave, roll and pitch, thesis (3.54)-(3.56):
//   Z = -rho g A_w z,   K = -Delta GM_T phi,   M = -Delta GM_L theta   (Delta = weight, m g)
// with A_w, GM_T, GM_L from the ship's particulars, plus the added mass and a linear damping of
// these three modes so that every ship is a stable 6-DOF body (the MMG hull is 3-DOF).
//
// The file gives (each required unless another component gives that term, see
// docs/tabular_model.md "one place decides"; no silent defaults):
//   heave_added_mass, roll_added_inertia, pitch_added_inertia: A_33 / m, A_44 / I_xx,
//       A_55 / I_yy (fractions of the rigid-body value about the origin);
//   heave_damping, roll_damping, pitch_damping: zeta, the fraction of critical damping,
//       B_ii = 2 zeta_i sqrt(C_ii (M_ii + A_ii)), C_33 = rho g A_w, C_44 = Delta GM_T,
//       C_55 = Delta GM_L, M_ii the rigid-body diagonal about the origin.
// Values used for the KVLCC2 ships (engineering estimates, see docs/kvlcc2.md): heave 1.0 / 0.20,
// roll 0.20 / 0.05, pitch 1.0 / 0.20 (added-mass fraction / zeta).
#include "ftsim/model/ship_model.hpp"

namespace ftsim {

struct HydrostaticsCoefficients {
  double heave_added_mass = 0, roll_added_inertia = 0, pitch_added_inertia = 0;
  double heave_damping = 0, roll_damping = 0, pitch_damping = 0;
  unsigned given = 0;  // VerticalTerm bits of the fields the file gives
};

/// Field names in VerticalTerm bit order.
inline constexpr const char* kHydrostaticsFields[6] = {"heave_added_mass",    "roll_added_inertia",
                                                       "pitch_added_inertia", "heave_damping",
                                                       "roll_damping",        "pitch_damping"};

class Hydrostatics : public ForceComponent {
 public:
  Hydrostatics(HydrostaticsCoefficients c, const ShipModel& m);
  std::string_view name() const override { return "hydrostatics"; }
  void add_mass(const ForceInput& in, Mat6& mass) const override;
  Vec6 forces(const ForceInput& in, ForceScratch& scratch) const override;
  unsigned provides() const override;

  /// Restoring coefficients C_33 (N/m, at the design density), C_44, C_55 (Nm/rad).
  double c33() const { return c33_; }
  double c44() const { return c44_; }
  double c55() const { return c55_; }
  /// Added mass / inertia A_33, A_44, A_55 and damping B_33, B_44, B_55.
  const Vec3& added() const { return added_; }
  const Vec3& damping() const { return damping_; }

 private:
  HydrostaticsCoefficients c_;
  double waterplane_area_, c33_, c44_, c55_;
  Vec3 added_, damping_;
};

}  // namespace ftsim
