#pragma once
// The dynamics as a function: xdot = f(t, x, actuators, environment), x = [eta(6), nu(6)].
// Equations: thesis (3.32)-(3.38) kinematics over ground, and
//   (M_RB + M_A) nu_dot = sum_k tau_k(nu_r) - c_RB(nu) + M_A nu_c_dot          (thesis 3.39-3.51)
// with nu_r = nu - nu_c the velocity relative to the water (the hydrodynamic components see nu_r)
// and nu_c_dot the body-frame rate of the current (added-mass term for current gradients and
// unsteady currents). For a uniform steady current this is exactly Galilean: the track relative
// to the water is the same as without current.
#include <Eigen/LU>
#include <array>
#include <deque>
#include <limits>
#include <utility>
#include <vector>

#include "ftsim/environment/environment.hpp"
#include "ftsim/model/ship_model.hpp"

namespace ftsim {

using StateVector = Eigen::Matrix<double, 12, 1>;

inline StateVector pack(const RigidState& s) {
  StateVector x;
  x << s.eta, s.nu;
  return x;
}
inline RigidState unpack(const StateVector& x) { return {x.head<6>(), x.tail<6>()}; }

/// Full breakdown of one evaluation, for output.
struct DynamicsBreakdown {
  EnvironmentSample env;
  Vec6 nu_r = Vec6::Zero();
  std::vector<Vec6> component_forces;  // in model component order
  // The named terms of each component (ForceComponent::term_names()), same order.
  std::vector<std::vector<Vec6>> term_forces;
  Vec6 total = Vec6::Zero();
  Vec6 nu_dot = Vec6::Zero();
  Mat6 added_mass = Mat6::Zero();  // sum of the components' added-mass matrices
  ForceScratch scratch;
};

/// How the RK4 stages (evaluations without a breakdown) get the bank geometry (bank lines, toes,
/// slopes, lateral profile); the evaluations with a breakdown (one per tick, at its end) always
/// sample it (docs/environment.md, "Bank geometry per stage, per tick or extrapolated").
enum class BankSampling {
  stage,        // sampled at every stage (the exact reference)
  tick,         // the last tick end's geometry held over the stages
  extrapolate,  // linear in time through the last two tick ends' geometry
};

/// One per run or thread: derivative() keeps per-object scratch (force scratch, factorised mass
/// matrix, held bank geometry), so one object must not be used by two threads at once.
class ShipDynamics {
 public:
  ShipDynamics(const ShipModel& model, const Environment& env);

  /// xdot = f(t, x). `act` are the actuator values at time t.
  void derivative(double t, const StateVector& x, const Actuators& act, StateVector& xdot,
                  DynamicsBreakdown* breakdown = nullptr) const;

  const ShipModel& model() const { return model_; }
  const Environment& environment() const { return env_; }

  /// Bank geometry of the evaluations without a breakdown (BankSampling); the evaluations with
  /// one sample it and keep it, in time order, for the next stages.
  void set_bank_sampling(BankSampling mode) { bank_mode_ = mode; }

  // What is sampled (docs/environment.md): the bank lines (contact events, output) only for an
  // evaluation with a breakdown, the lateral profile only if a component of the model reads it;
  // the forces do not depend on anything else of the banks, so they are the same either way.

 private:
  // Keep the bank sample of an evaluation with a breakdown at time t; the geometry for a stage
  // at time t (held, or its profile extrapolated into `out`), or null to sample it.
  // The extrapolation factor s: value = v1 + s (v1 - v0).
  void keep_banks(double t, const EnvironmentSample& e) const;
  const BankSample* stage_banks(double t, BankSample& out, double& s) const;

  const ShipModel& model_;
  const Environment& env_;
  Mat6 m_rb_;
  // Values one component hands to a later one within an evaluation (propeller loading for the
  // rudders). Owned by this run's dynamics, reset every evaluation; components run in the
  // model's dependency order (ShipModel::components()).
  mutable ForceScratch scratch_;
  mutable EnvironmentSample sample_;  // the sample of the current evaluation (reused, not rebuilt)
  // M_RB + M_A factorised for the last added-mass matrix seen (it changes only with T/h or
  // depth, so the 6x6 LU is reused until M_A differs), and the held bank geometry.
  BankSampling bank_mode_ = BankSampling::stage;
  // The bank samples of the last two evaluations with a breakdown ([latest_] the later) and their
  // times.
  mutable int banks_kept_ = 0;
  mutable int latest_ = 0;
  mutable double bank_t_[2] = {0.0, 0.0};
  mutable BankSample bank_hist_[2];
  mutable std::array<double, 3> depth_hist_[2] = {};  // depth, depth_bow, depth_stern
  mutable bool inside_hist_[2] = {true, true};
  mutable Mat6 m_a_last_ = Mat6::Constant(std::numeric_limits<double>::quiet_NaN());
  mutable Eigen::PartialPivLU<Mat6> lu_;
  // Output terms per component, and the components with acceleration forces (retardation):
  // their instantaneous values at the recorded evaluations (one per tick) for the kernel.
  std::vector<std::size_t> term_count_;
  std::vector<std::size_t> accel_components_;
  mutable std::vector<std::deque<std::pair<double, Vec6>>> accel_history_;
};

/// F(t) = integral_0^{s_end} k(s) F(t - s) ds by the trapezoidal rule over the lags of the
/// current value (s = 0) and of the history samples (times before t, oldest first); no history
/// = steady before it (zero acceleration forces). Exposed for tests.
Vec6 convolve_kernel(const math::Table1D& kernel,
                     const std::deque<std::pair<double, Vec6>>& history, double t, const Vec6& now);

}  // namespace ftsim
