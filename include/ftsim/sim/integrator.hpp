#pragma once
// Integrators, selected by name ("rk4", "cvode"). They only see xdot = f(t, x).
// The run loop calls advance() once per tick; the right-hand side is smooth inside a tick
// (actuators move linearly within it) and may have a kink at tick boundaries.
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ftsim/core/registry.hpp"
#include "ftsim/sim/dynamics.hpp"

namespace ftsim {

using Rhs = std::function<void(double t, const StateVector& x, StateVector& xdot)>;

struct IntegratorOptions {
  int substeps = 1;        // rk4: steps per tick
  double rtol = 1e-8;      // cvode
  double atol = 1e-9;      // cvode (absolute, on every component)
  int max_steps = 100000;  // cvode: internal steps per tick before giving up
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual std::string_view name() const = 0;
  /// Advance x from t0 to t1. The Rhs object stays valid only for this call.
  virtual void advance(const Rhs& f, double t0, double t1, StateVector& x) = 0;
  /// The same, given xdot0 = f(t0, x) already evaluated by the caller (first-same-as-last: the
  /// run loop evaluates the end-of-tick derivative for its output anyway). Default: ignore it.
  virtual void advance_from(const Rhs& f, double t0, double t1, StateVector& x,
                            const StateVector& xdot0) {
    (void)xdot0;
    advance(f, t0, t1, x);
  }
  /// Forget internal history (call after an external change of the state).
  virtual void reset() {}
  /// Right-hand-side evaluations so far (for benchmarks).
  long evaluations() const { return evaluations_; }

 protected:
  long evaluations_ = 0;
};

/// The integrators by name: each registers its factory (integrator_rk4.cpp, integrator_cvode.cpp).
using IntegratorFactory = std::function<std::unique_ptr<Integrator>(const IntegratorOptions&)>;
using IntegratorRegistry = Registry<IntegratorFactory>;

/// Names known to make_integrator() (the registry's keys).
std::vector<std::string> integrator_names();
/// Create by name; unknown name -> InputError (did-you-mean, the known ones).
std::unique_ptr<Integrator> make_integrator(const std::string& name,
                                            const IntegratorOptions& opt = {});

}  // namespace ftsim
