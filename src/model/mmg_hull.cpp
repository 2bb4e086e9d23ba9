// MMG hull forces, Yasukawa & Yoshimura (2015) eq. (7)-(9), and the added masses of eq. (4).
#include <algorithm>
#include <cmath>

#include "ftsim/core/units.hpp"
#include "ftsim/model/mmg.hpp"

namespace ftsim {

MmgHull::MmgHull(MmgHullCoefficients c, const Particulars& p)
    : c_(c),
      lpp_(p.lpp),
      draft_(p.draft),
      rho_design_(p.rho),
      u_floor_(kMmgSpeedFloor * std::sqrt(units::g * p.lpp)) {}

void MmgHull::add_mass(const ForceInput& in, Mat6& mass) const {
  const double rho = in.env ? in.env->rho : rho_design_;
  const double q = 0.5 * rho * lpp_ * lpp_ * draft_;
  mass(kSurge, kSurge) += c_.mx * q;
  mass(kSway, kSway) += c_.my * q;
  mass(kYaw, kYaw) += c_.jz * q * lpp_ * lpp_;
}

Vec6 MmgHull::forces(const ForceInput& in, ForceScratch&) const {
  const double rho = in.env ? in.env->rho : rho_design_;
  const double u = in.nu_r[kSurge], v = in.nu_r[kSway], r = in.nu_r[kYaw];
  const double U2 = u * u + v * v;
  const double U = std::sqrt(U2);
  // v' and r' with a small speed floor: the forces q U^2 X'(v', r') then go to zero smoothly as
  // U -> 0 instead of 0 * inf (the v'^3, r'^3 terms scale as 1/U in dimensional form).
  const double Ue = std::max(U, u_floor_);
  const double vp = v / Ue, rp = r * lpp_ / Ue;
  const double q = 0.5 * rho * lpp_ * draft_ * U2;
  // Resistance -R'_0 U^2 opposes the motion: sign follows u, blended linearly for drift angles
  // beyond ~84 deg so the force stays continuous through u = 0 (Y&Y covers u > 0 only).
  const double along = U > 0 ? std::clamp(10.0 * u / U, -1.0, 1.0) : 1.0;
  const double vp2 = vp * vp, rp2 = rp * rp;
  const double Xp = -c_.r0 * along + c_.xvv * vp2 + c_.xvr * vp * rp + c_.xrr * rp2 +
                    c_.xvvvv * vp2 * vp2;  // (7)
  const double Yp = c_.yv * vp + c_.yr * rp + c_.yvvv * vp2 * vp + c_.yvvr * vp2 * rp +
                    c_.yvrr * vp * rp2 + c_.yrrr * rp2 * rp;  // (8)
  const double Np = c_.nv * vp + c_.nr * rp + c_.nvvv * vp2 * vp + c_.nvvr * vp2 * rp +
                    c_.nvrr * vp * rp2 + c_.nrrr * rp2 * rp;  // (9)
  Vec6 f = Vec6::Zero();
  f[kSurge] = q * Xp;
  f[kSway] = q * Yp;
  f[kYaw] = q * lpp_ * Np;
  // Added-mass Coriolis terms of Y&Y eq. (4): (m + m_x) u_dot - (m + m_y) v r = X and
  // (m + m_y) v_dot + (m + m_x) u r = Y; the rigid-body parts are in ShipModel.
  const double qm = 0.5 * rho * lpp_ * lpp_ * draft_;
  f[kSurge] += c_.my * qm * v * r;
  f[kSway] -= c_.mx * qm * u * r;
  f[kRoll] = -c_.z_h * f[kSway];  // side force acting z_H below the origin
  return f;
}

}  // namespace ftsim
