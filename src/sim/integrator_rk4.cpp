#include "ftsim/sim/integrator_rk4.hpp"

namespace ftsim {

void Rk4Integrator::advance(const Rhs& f, double t0, double t1, StateVector& x) {
  steps(f, t0, t1, x, nullptr);
}

void Rk4Integrator::advance_from(const Rhs& f, double t0, double t1, StateVector& x,
                                 const StateVector& xdot0) {
  steps(f, t0, t1, x, &xdot0);
}

void Rk4Integrator::steps(const Rhs& f, double t0, double t1, StateVector& x,
                          const StateVector* xdot0) {
  const int n = opt_.substeps < 1 ? 1 : opt_.substeps;
  const double h = (t1 - t0) / n;
  StateVector k1, k2, k3, k4, tmp;
  double t = t0;
  for (int i = 0; i < n; ++i) {
    if (i == 0 && xdot0) {
      k1 = *xdot0;  // the caller's f(t0, x): first-same-as-last
    } else {
      f(t, x, k1);
      ++evaluations_;
    }
    tmp = x + 0.5 * h * k1;
    f(t + 0.5 * h, tmp, k2);
    tmp = x + 0.5 * h * k2;
    f(t + 0.5 * h, tmp, k3);
    tmp = x + h * k3;
    f(t + h, tmp, k4);
    x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    t = t0 + (i + 1) * h;
  }
  evaluations_ += 3L * n;
}

namespace {
const Registrar<IntegratorFactory> kRk4("rk4", [](const IntegratorOptions& opt) {
  return std::unique_ptr<Integrator>(std::make_unique<Rk4Integrator>(opt));
});
}  // namespace

std::vector<std::string> integrator_names() { return IntegratorRegistry::instance().keys(); }

std::unique_ptr<Integrator> make_integrator(const std::string& name, const IntegratorOptions& opt) {
  return IntegratorRegistry::instance().get(name, "integrator")(opt);
}

}  // namespace ftsim
