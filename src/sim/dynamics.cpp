#include "ftsim/sim/dynamics.hpp"

#include <cmath>

#include "ftsim/core/error.hpp"

namespace ftsim {

ShipDynamics::ShipDynamics(const ShipModel& model, const Environment& env)
    : model_(model), env_(env), m_rb_(model.rigid_body_mass()) {}

void ShipDynamics::derivative(double t, const StateVector& x, const Actuators& act,
                              StateVector& xdot, DynamicsBreakdown* bd) const {
  const Vec6 eta = x.head<6>();
  const Vec6 nu = x.tail<6>();
  const double phi = eta[kRoll], theta = eta[kPitch], psi = eta[kYaw];
  // rotation_body_to_earth and euler_rate_transform (core/types.cpp), the same expressions with
  // the sines and cosines taken once.
  const double cf = std::cos(phi), sf = std::sin(phi);
  const double ct = std::cos(theta), st = std::sin(theta), tt = std::tan(theta);
  const double cp = std::cos(psi), sp = std::sin(psi);
  Mat3 R, T;
  R << cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st,  //
      sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf,   //
      -st, ct * sf, ct * cf;
  T << 1, sf * tt, cf * tt,  //
      0, cf, -sf,            //
      0, sf / ct, cf / ct;

  // Kinematics over ground, thesis (3.32).
  xdot.head<3>() = R * nu.head<3>();
  xdot.segment<3>(3) = T * nu.tail<3>();

  SampleNeeds needs;
  needs.bank_lines = bd != nullptr;
  needs.bank_profile = model_.reads_bank_profile();
  if (hold_banks_ && !bd && have_banks_) needs.held_banks = &banks_;
  EnvironmentSample& env = sample_;
  env_.sample_into(t, eta, nu, model_.particulars, needs, env);
  if (hold_banks_ && bd) {
    banks_ = env.bank;
    have_banks_ = true;
  }

  // Velocity relative to the water; current given in the earth frame (flowing towards).
  Vec6 nu_c = Vec6::Zero();
  nu_c.head<3>() = R.transpose() * env.current;
  Vec6 nu_c_dot = Vec6::Zero();
  // d/dt (R^T v_c) = -w x (R^T v_c) + R^T dv_c/dt (material rate along the path).
  nu_c_dot.head<3>() = -nu.tail<3>().cross(nu_c.head<3>()) + R.transpose() * env.current_rate;
  const Vec6 nu_r = nu - nu_c;

  ForceInput in;
  in.t = t;
  in.eta = eta;
  in.nu = nu;
  in.nu_r = nu_r;
  in.act = &act;
  in.env = &env;

  ForceScratch& scratch = scratch_;
  scratch.resize(model_.propellers.size());

  Mat6 m_a = Mat6::Zero();
  Vec6 tau = Vec6::Zero();
  if (bd) bd->component_forces.clear();
  for (const auto& c : model_.components()) {
    c->add_mass(in, m_a);
    const Vec6 f = c->forces(in, scratch);
    tau += f;
    if (bd) bd->component_forces.push_back(f);
  }

  if (m_a != m_a_last_) {  // factorise only when the added mass changed (depth, T/h)
    lu_.compute(m_rb_ + m_a);
    m_a_last_ = m_a;
  }
  const Vec6 rhs = tau - model_.rigid_body_coriolis(nu) + m_a * nu_c_dot;
  const Vec6 nu_dot = lu_.solve(rhs);
  xdot.tail<6>() = nu_dot;

  if (bd) {
    bd->env = env;
    bd->nu_r = nu_r;
    bd->total = tau;
    bd->nu_dot = nu_dot;
    bd->added_mass = m_a;
    bd->scratch = scratch;
  }
}

}  // namespace ftsim
