#pragma once
#include "ftsim/sim/integrator.hpp"

namespace ftsim {

/// Classical fixed-step 4th-order Runge-Kutta (substeps per tick).
class Rk4Integrator : public Integrator {
 public:
  explicit Rk4Integrator(const IntegratorOptions& opt) : opt_(opt) {}
  std::string_view name() const override { return "rk4"; }
  void advance(const Rhs& f, double t0, double t1, StateVector& x) override;
  void advance_from(const Rhs& f, double t0, double t1, StateVector& x,
                    const StateVector& xdot0) override;

 private:
  void steps(const Rhs& f, double t0, double t1, StateVector& x, const StateVector* xdot0);
  IntegratorOptions opt_;
};

}  // namespace ftsim
