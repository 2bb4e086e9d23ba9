#include "ftsim/sim/integrator_cvode.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <string>

#include "ftsim/core/error.hpp"
#include "ftsim/sim/integrator_rk4.hpp"

namespace ftsim {

struct CvodeIntegrator::Impl {
  SUNContext ctx = nullptr;
  void* mem = nullptr;
  N_Vector y = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  const Rhs* rhs = nullptr;
  long* evaluations = nullptr;
};

namespace {
int cvode_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* impl = static_cast<CvodeIntegrator::Impl*>(user);
  Eigen::Map<const StateVector> x(N_VGetArrayPointer(y));
  StateVector xd;
  (*impl->rhs)(t, StateVector(x), xd);
  Eigen::Map<StateVector>(N_VGetArrayPointer(ydot)) = xd;
  ++*impl->evaluations;
  for (int i = 0; i < 12; ++i)
    if (!std::isfinite(xd[i])) return 1;  // recoverable: CVODE retries with a smaller step
  return 0;
}
void check(int flag, const char* what) {
  if (flag < 0)
    throw SimulationError(std::string("CVODE ") + what + " failed, flag " + std::to_string(flag));
}
}  // namespace

CvodeIntegrator::CvodeIntegrator(const IntegratorOptions& opt) : impl_(new Impl), opt_(opt) {
  check(SUNContext_Create(nullptr, &impl_->ctx), "context");
  impl_->y = N_VNew_Serial(12, impl_->ctx);
  impl_->mem = CVodeCreate(CV_BDF, impl_->ctx);
  if (!impl_->mem || !impl_->y) throw SimulationError("CVODE: out of memory");
  impl_->evaluations = &evaluations_;
}

CvodeIntegrator::~CvodeIntegrator() {
  if (impl_->mem) CVodeFree(&impl_->mem);
  if (impl_->LS) SUNLinSolFree(impl_->LS);
  if (impl_->A) SUNMatDestroy(impl_->A);
  if (impl_->y) N_VDestroy(impl_->y);
  if (impl_->ctx) SUNContext_Free(&impl_->ctx);
  delete impl_;
}

void CvodeIntegrator::advance(const Rhs& f, double t0, double t1, StateVector& x) {
  impl_->rhs = &f;
  Eigen::Map<StateVector> y(N_VGetArrayPointer(impl_->y));
  // Continue the integration when the caller hands back the state we ended with; else restart.
  if (initialised_ && (t0 != t_last_ || x != x_last_)) initialised_ = false;
  if (!initialised_) {
    y = x;
    if (!impl_->A) {
      check(CVodeInit(impl_->mem, cvode_rhs, t0, impl_->y), "init");
      check(CVodeSetUserData(impl_->mem, impl_), "user data");
      impl_->A = SUNDenseMatrix(12, 12, impl_->ctx);
      impl_->LS = SUNLinSol_Dense(impl_->y, impl_->A, impl_->ctx);
      check(CVodeSetLinearSolver(impl_->mem, impl_->LS, impl_->A), "linear solver");
    } else {
      check(CVodeReInit(impl_->mem, t0, impl_->y), "reinit");
    }
    check(CVodeSStolerances(impl_->mem, opt_.rtol, opt_.atol), "tolerances");
    check(CVodeSetMaxNumSteps(impl_->mem, opt_.max_steps), "max steps");
    initialised_ = true;
  }
  check(CVodeSetStopTime(impl_->mem, t1), "stop time");
  sunrealtype t = t0;
  const int flag = CVode(impl_->mem, t1, impl_->y, &t, CV_NORMAL);
  if (flag < 0)
    throw SimulationError("CVODE failed at t = " + std::to_string(t) + " s (flag " +
                          std::to_string(flag) + ")");
  x = y;
  t_last_ = t1;
  x_last_ = x;
}

namespace {
const Registrar<IntegratorFactory> kCvode("cvode", [](const IntegratorOptions& opt) {
  return std::unique_ptr<Integrator>(std::make_unique<CvodeIntegrator>(opt));
});
}  // namespace

}  // namespace ftsim
