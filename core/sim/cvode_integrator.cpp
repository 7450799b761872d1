// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/cvode_integrator.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include "pdm/error.h"

namespace pdm {
namespace {

int rhsThunk(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  static_cast<OdeSystem*>(user)->derivatives(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

int rootThunk(sunrealtype t, N_Vector y, sunrealtype* g, void* user) {
  static_cast<OdeSystem*>(user)->roots(t, N_VGetArrayPointer(y), g);
  return 0;
}

void check(int flag, const char* what) {
  if (flag < 0)
    throw std::runtime_error(std::string("CVODE: ") + what + " failed (" + std::to_string(flag) + ")");
}

// CVODE reports warnings through its error handler on stderr; the simulator reports outcomes as data.
void silentErrorHandler(int, const char*, const char*, char*, void*) {}

}  // namespace

struct CvodeIntegrator::Impl {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  N_Vector dky = nullptr;  // interpolate()'s output
  N_Vector abstol = nullptr;
  SUNMatrix jac = nullptr;
  SUNLinearSolver solver = nullptr;
  void* mem = nullptr;
  std::vector<int> root_info;

  ~Impl() {
    if (mem) CVodeFree(&mem);
    if (solver) SUNLinSolFree(solver);
    if (jac) SUNMatDestroy(jac);
    if (abstol) N_VDestroy(abstol);
    if (dky) N_VDestroy(dky);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

CvodeIntegrator::CvodeIntegrator(OdeSystem& system, const IntegratorOptions& options)
    : impl_(std::make_unique<Impl>()), system_(system), n_(system.size()) {
  if (!options.valid()) throw ConfigurationError("CvodeIntegrator: invalid options", "IntegratorOptions");
  if (!options.atol.empty() && static_cast<int>(options.atol.size()) != n_)
    throw ConfigurationError("CvodeIntegrator: atol needs one value per state", "IntegratorOptions.atol");
  Impl& m = *impl_;
  check(SUNContext_Create(nullptr, &m.ctx), "SUNContext_Create");
  m.y = N_VNew_Serial(n_, m.ctx);
  m.dky = N_VNew_Serial(n_, m.ctx);
  m.abstol = N_VNew_Serial(n_, m.ctx);
  double* a = N_VGetArrayPointer(m.abstol);
  double* y = N_VGetArrayPointer(m.y);
  for (int i = 0; i < n_; ++i) {
    a[i] = options.atol.empty() ? 1e-8 : options.atol[i];
    y[i] = 0.0;
  }
  m.mem = CVodeCreate(CV_BDF, m.ctx);
  if (!m.mem) throw std::runtime_error("CVODE: CVodeCreate failed");
  check(CVodeInit(m.mem, rhsThunk, 0.0, m.y), "CVodeInit");
  check(CVodeSetUserData(m.mem, &system_), "CVodeSetUserData");
  check(CVodeSVtolerances(m.mem, options.rtol, m.abstol), "CVodeSVtolerances");
  m.jac = SUNDenseMatrix(n_, n_, m.ctx);
  m.solver = SUNLinSol_Dense(m.y, m.jac, m.ctx);
  check(CVodeSetLinearSolver(m.mem, m.solver, m.jac), "CVodeSetLinearSolver");
  check(CVodeSetMaxStep(m.mem, options.max_step_s), "CVodeSetMaxStep");
  check(CVodeSetMaxNumSteps(m.mem, options.max_steps), "CVodeSetMaxNumSteps");
  check(CVodeSetErrHandlerFn(m.mem, silentErrorHandler, nullptr), "CVodeSetErrHandlerFn");
  const int nroots = system_.rootCount();
  if (nroots > 0) {
    check(CVodeRootInit(m.mem, nroots, rootThunk), "CVodeRootInit");
    m.root_info.assign(nroots, 0);
  }
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::reset(double t0, const double* y0, double first_step_s) {
  Impl& m = *impl_;
  double* y = N_VGetArrayPointer(m.y);
  for (int i = 0; i < n_; ++i) y[i] = y0[i];
  check(CVodeReInit(m.mem, t0, m.y), "CVodeReInit");
  check(CVodeSetInitStep(m.mem, first_step_s), "CVodeSetInitStep");
  t_ = t0;
  stepped_ = false;
  since_reset_ = {};  // CVodeReInit zeroes CVODE's own counters
}

CvodeIntegrator::Advance CvodeIntegrator::advance(double t_end, double t_stop) {
  return run(t_end, std::max(t_end, t_stop), CV_NORMAL);
}

CvodeIntegrator::Advance CvodeIntegrator::step(double t_stop) {
  return run(t_stop, t_stop, CV_ONE_STEP);
}

void CvodeIntegrator::interpolate(double t, double* y) const {
  check(CVodeGetDky(impl_->mem, t, 0, impl_->dky), "CVodeGetDky");
  const double* v = N_VGetArrayPointer(impl_->dky);
  for (int i = 0; i < n_; ++i) y[i] = v[i];
}

CvodeIntegrator::Advance CvodeIntegrator::run(double t_end, double t_stop, int task) {
  Impl& m = *impl_;
  Advance out;
  if (!(t_end > t_)) {
    out.status = Status::ReachedTime;
    out.t = t_;
    return out;
  }
  check(CVodeSetStopTime(m.mem, t_stop), "CVodeSetStopTime");
  double t_reached = t_;
  const int flag = CVode(m.mem, t_end, m.y, &t_reached, task);
  const Stats now = readCounters();
  totals_.steps += now.steps - since_reset_.steps;
  totals_.rhs_evals += now.rhs_evals - since_reset_.rhs_evals;
  totals_.newton_iters += now.newton_iters - since_reset_.newton_iters;
  totals_.jacobian_evals += now.jacobian_evals - since_reset_.jacobian_evals;
  totals_.error_test_fails += now.error_test_fails - since_reset_.error_test_fails;
  totals_.root_evals += now.root_evals - since_reset_.root_evals;
  since_reset_ = now;
  t_ = t_reached;
  stepped_ = true;
  out.t = t_reached;
  if (flag == CV_ROOT_RETURN) {
    CVodeGetRootInfo(m.mem, m.root_info.data());
    out.status = Status::Root;
    out.roots = m.root_info;
  } else if (flag >= 0) {
    out.status = Status::ReachedTime;
  } else {
    out.status = Status::Error;
  }
  return out;
}

CvodeIntegrator::Stats CvodeIntegrator::readCounters() const {
  Stats s;
  void* mem = impl_->mem;
  CVodeGetNumSteps(mem, &s.steps);
  CVodeGetNumRhsEvals(mem, &s.rhs_evals);
  CVodeGetNumNonlinSolvIters(mem, &s.newton_iters);
  CVodeGetNumJacEvals(mem, &s.jacobian_evals);
  CVodeGetNumErrTestFails(mem, &s.error_test_fails);
  CVodeGetNumGEvals(mem, &s.root_evals);
  return s;
}

const double* CvodeIntegrator::state() const {
  return N_VGetArrayPointer(impl_->y);
}

}  // namespace pdm
