// integrator.cpp — CVODE (Adams / BDF), ARKODE ERKStep and a fixed-step RK4 behind one seam.
// The only file that includes SUNDIALS (STYLE.md). References in integrator.hpp.
#include "adcs/integrator.hpp"

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "adcs/error.hpp"

namespace adcs {

IntegratorMethod integrator_method_from_string(const std::string& s) {
  if (s == "cvode_adams") return IntegratorMethod::cvode_adams;
  if (s == "cvode_bdf") return IntegratorMethod::cvode_bdf;
  if (s == "arkode_erk") return IntegratorMethod::arkode_erk;
  if (s == "arkode_rk4") return IntegratorMethod::arkode_rk4;
  if (s == "rk4") return IntegratorMethod::rk4;
  throw ConfigError("integrator.method: \"" + s +
                    "\" is not allowed; one of \"cvode_adams\", \"cvode_bdf\", \"arkode_erk\", \"arkode_rk4\", \"rk4\"");
}

std::string to_string(IntegratorMethod m) {
  switch (m) {
    case IntegratorMethod::cvode_adams: return "cvode_adams";
    case IntegratorMethod::cvode_bdf: return "cvode_bdf";
    case IntegratorMethod::arkode_erk: return "arkode_erk";
    case IntegratorMethod::arkode_rk4: return "arkode_rk4";
    case IntegratorMethod::rk4: return "rk4";
  }
  return "?";
}

void IntegratorSettings::validate() const {
  auto bad = [](const char* key, double v, const char* allowed) {
    std::ostringstream os;
    os << key << " = " << v << " is not allowed: " << allowed;
    throw ConfigError(os.str());
  };
  if (!(std::isfinite(rtol) && rtol >= 1e-15 && rtol <= 1e-2)) bad("integrator.rtol", rtol, "must be in [1e-15, 1e-2]");
  if (!(std::isfinite(atol) && atol > 0 && atol <= 1)) bad("integrator.atol", atol, "must be in (0, 1]");
  if (!(std::isfinite(rk4_step) && rk4_step > 0 && rk4_step <= 10))
    bad("integrator.rk4_step_s", rk4_step, "must be in (0, 10] s");
  if (!(max_steps >= 10)) bad("integrator.max_steps", static_cast<double>(max_steps), "must be >= 10");
}

namespace {

// A segment t1 - t0 computed from sample times k dt carries a rounding error that grows with t (~7e-9 s at one
// year): a step may exceed h_max by this relative slack rather than be split in two.
constexpr double step_slack = 1e-6;

struct Callback {
  RhsFunction f;
  void* user;
  long evals = 0;
};

int sundials_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
  auto* cb = static_cast<Callback*>(data);
  ++cb->evals;
  cb->f(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), cb->user);
  return 0;
}

/// The text of a SUNDIALS return flag: *GetReturnFlagName returns a malloc'd string that the caller frees.
std::string flag_name(char* name) {
  std::string s = name ? name : "unknown flag";
  std::free(name);
  return s;
}

std::string at_time(double t) {
  std::ostringstream os;
  os.precision(10);
  os << "t = " << t << " s";
  return os.str();
}

// ---- CVODE -------------------------------------------------------------------------------------------------
class CvodeIntegrator final : public Integrator {
 public:
  CvodeIntegrator(const IntegratorSettings& s, int n, RhsFunction f, void* user) : s_(s), n_(n), cb_{f, user} {
    if (SUNContext_Create(nullptr, &ctx_) != 0) throw NumericalError("CVODE: cannot create a SUNDIALS context");
    y_ = N_VNew_Serial(n_, ctx_);
    N_VConst(0.0, y_);
    const bool bdf = s.method == IntegratorMethod::cvode_bdf;
    mem_ = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, ctx_);
    if (!mem_ || !y_) throw NumericalError("CVODE: cannot allocate the solver");
    check(CVodeInit(mem_, sundials_rhs, 0.0, y_), "CVodeInit");
    check(CVodeSetErrFile(mem_, nullptr), "CVodeSetErrFile");  // failures reach the caller as NumericalError
    check(CVodeSetUserData(mem_, &cb_), "CVodeSetUserData");
    check(CVodeSStolerances(mem_, s.rtol, s.atol), "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(mem_, s.max_steps), "CVodeSetMaxNumSteps");
    if (bdf) {
      A_ = SUNDenseMatrix(n_, n_, ctx_);
      ls_ = SUNLinSol_Dense(y_, A_, ctx_);
      check(CVodeSetLinearSolver(mem_, ls_, A_), "CVodeSetLinearSolver");
    } else {
      // Non-stiff: Adams-Moulton corrected by fixed-point iteration, no Jacobian [1].
      nls_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
      check(CVodeSetNonlinearSolver(mem_, nls_), "CVodeSetNonlinearSolver");
    }
  }
  ~CvodeIntegrator() override {
    CVodeFree(&mem_);
    if (nls_) SUNNonlinSolFree(nls_);
    if (ls_) SUNLinSolFree(ls_);
    if (A_) SUNMatDestroy(A_);
    N_VDestroy(y_);
    SUNContext_Free(&ctx_);
  }
  void reset(double t0, const double* x0) override {
    long steps = 0;  // CVodeReInit zeroes the solver's counters: keep a running total
    CVodeGetNumSteps(mem_, &steps);
    steps_before_ += steps;
    std::copy(x0, x0 + n_, N_VGetArrayPointer(y_));
    check(CVodeReInit(mem_, t0, y_), "CVodeReInit");
    t_ = t0;
    ++restarts_;
  }
  void advance(double t1, double* x) override {
    if (t1 > t_) {
      check(CVodeSetStopTime(mem_, t1), "CVodeSetStopTime");
      double tret = t_;
      const int flag = CVode(mem_, t1, y_, &tret, CV_NORMAL);
      if (flag < 0) {
        throw NumericalError("CVODE failed at " + at_time(tret) + " (integrating to " + at_time(t1) + "): " +
                             flag_name(CVodeGetReturnFlagName(flag)));
      }
      t_ = t1;
    }
    std::copy(N_VGetArrayPointer(y_), N_VGetArrayPointer(y_) + n_, x);
  }
  IntegratorStats stats() const override {
    long steps = 0;
    CVodeGetNumSteps(mem_, &steps);
    return {steps_before_ + steps, cb_.evals, restarts_};
  }

 private:
  void check(int flag, const char* what) {
    if (flag < 0)
      throw NumericalError(std::string("CVODE: ") + what + " failed: " + flag_name(CVodeGetReturnFlagName(flag)));
  }
  IntegratorSettings s_;
  int n_;
  Callback cb_;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr;
  void* mem_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  SUNNonlinearSolver nls_ = nullptr;
  double t_ = 0;
  long restarts_ = 0;
  long steps_before_ = 0;
};

// ---- ARKODE explicit Runge-Kutta ----------------------------------------------------------------------------
// Adaptive Dormand-Prince 5(4), or the classical RK4 tableau at a fixed step (arkode_rk4) [2].
class ErkIntegrator final : public Integrator {
 public:
  ErkIntegrator(const IntegratorSettings& s, int n, RhsFunction f, void* user)
      : n_(n), cb_{f, user}, fixed_(s.method == IntegratorMethod::arkode_rk4), h_max_(s.rk4_step) {
    if (SUNContext_Create(nullptr, &ctx_) != 0) throw NumericalError("ARKODE: cannot create a SUNDIALS context");
    y_ = N_VNew_Serial(n_, ctx_);
    N_VConst(0.0, y_);
    N_VEnableFusedOps_Serial(y_, SUNTRUE);  // one fused linear combination per stage instead of a chain of axpys
    mem_ = ERKStepCreate(sundials_rhs, 0.0, y_, ctx_);
    if (!mem_) throw NumericalError("ARKODE: cannot allocate ERKStep");
    check(ERKStepSetUserData(mem_, &cb_), "ERKStepSetUserData");
    check(ERKStepSetErrFile(mem_, nullptr), "ERKStepSetErrFile");
    check(ERKStepSStolerances(mem_, s.rtol, s.atol), "ERKStepSStolerances");
    check(ERKStepSetMaxNumSteps(mem_, s.max_steps), "ERKStepSetMaxNumSteps");
    if (fixed_) {
      // Classical RK4: c = (0, 1/2, 1/2, 1), A below the diagonal, b = (1, 2, 2, 1) / 6; no embedding.
      double c[4] = {0, 0.5, 0.5, 1};
      double A[16] = {0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1, 0};
      double b[4] = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6};
      ARKodeButcherTable B = ARKodeButcherTable_Create(4, 4, 0, c, A, b, nullptr);
      if (!B) throw NumericalError("ARKODE: cannot create the RK4 table");
      const int flag = ERKStepSetTable(mem_, B);
      ARKodeButcherTable_Free(B);
      check(flag, "ERKStepSetTable");
    } else {
      check(ERKStepSetTableNum(mem_, ARKODE_DORMAND_PRINCE_7_4_5), "ERKStepSetTableNum");
    }
  }
  ~ErkIntegrator() override {
    ERKStepFree(&mem_);
    N_VDestroy(y_);
    SUNContext_Free(&ctx_);
  }
  void reset(double t0, const double* x0) override {
    std::copy(x0, x0 + n_, N_VGetArrayPointer(y_));
    // Reset (not ReInit): a one-step method carries nothing across the input jump; the stored derivative is
    // recomputed from the new state and inputs, the counters and options are kept.
    check(ERKStepReset(mem_, t0, y_), "ERKStepReset");
    t_ = t0;
    fresh_ = true;
    ++restarts_;
  }
  void advance(double t1, double* x) override {
    if (t1 > t_) {
      check(ERKStepSetStopTime(mem_, t1), "ERKStepSetStopTime");
      if (fixed_) {
        // equal steps no longer than h_max that end exactly at t1
        const double span = t1 - t_;
        const double m = std::max(1.0, std::ceil(span / h_max_ - step_slack));
        check(ERKStepSetFixedStep(mem_, span / m), "ERKStepSetFixedStep");
      } else if (fresh_) {
        // Restart strategy: try the whole segment (a control period) as the first step; the error test cuts
        // it when needed. ERKStep's own first-step estimate after each restart starts far smaller.
        check(ERKStepSetInitStep(mem_, t1 - t_), "ERKStepSetInitStep");
      }
      fresh_ = false;
      double tret = t_;
      const int flag = ERKStepEvolve(mem_, t1, y_, &tret, ARK_NORMAL);
      if (flag < 0)
        throw NumericalError("ARKODE failed at " + at_time(tret) + " (integrating to " + at_time(t1) +
                             "): " + flag_name(ERKStepGetReturnFlagName(flag)));
      const double* y = N_VGetArrayPointer(y_);
      for (int i = 0; i < n_; ++i)  // a fixed step has no error test to notice a NaN
        if (!std::isfinite(y[i]))
          throw NumericalError("ARKODE: the state is not finite (NaN or Inf) at " + at_time(t1) + ", component " +
                               std::to_string(i));
      t_ = t1;
    }
    std::copy(N_VGetArrayPointer(y_), N_VGetArrayPointer(y_) + n_, x);
  }
  IntegratorStats stats() const override {
    long steps = 0;
    ERKStepGetNumSteps(mem_, &steps);
    return {steps, cb_.evals, restarts_};
  }

 private:
  void check(int flag, const char* what) {
    if (flag < 0)
      throw NumericalError(std::string("ARKODE: ") + what + " failed: " + flag_name(ERKStepGetReturnFlagName(flag)));
  }
  int n_;
  Callback cb_;
  bool fixed_;
  double h_max_;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr;
  void* mem_ = nullptr;
  double t_ = 0;
  bool fresh_ = true;
  long restarts_ = 0;
};

// ---- classical RK4, fixed step ---------------------------------------------------------------------------
class Rk4Integrator final : public Integrator {
 public:
  Rk4Integrator(const IntegratorSettings& s, int n, RhsFunction f, void* user)
      : h_max_(s.rk4_step), n_(n), f_(f), user_(user), x_(n), k1_(n), k2_(n), k3_(n), k4_(n), tmp_(n) {}
  void reset(double t0, const double* x0) override {
    std::copy(x0, x0 + n_, x_.begin());
    t_ = t0;
    ++restarts_;
  }
  void advance(double t1, double* x) override {
    const double span = t1 - t_;
    if (span > 0) {
      // Equal steps no longer than h_max (1 + step_slack).
      const long m = rk4_steps(span);
      const double h = span / static_cast<double>(m);
      for (long j = 0; j < m; ++j) step(t_ + h * static_cast<double>(j), h);
      for (int i = 0; i < n_; ++i)
        if (!std::isfinite(x_[i]))
          throw NumericalError("RK4: the state is not finite (NaN or Inf) at " + at_time(t1) + ", component " +
                               std::to_string(i));
      t_ = t1;
    }
    std::copy(x_.begin(), x_.end(), x);
  }
  IntegratorStats stats() const override { return {steps_, evals_, restarts_}; }
  long rk4_steps(double span) const override {
    // every period of a run has the same span, or nearly: the last one's count, computed once per span
    if (span != memo_span_) {
      memo_span_ = span;
      memo_steps_ = span > 0 ? std::max(1L, static_cast<long>(std::ceil(span / h_max_ - step_slack))) : 0;
    }
    return memo_steps_;
  }
  void rk4_done_outside(double t1, const double* x, long steps) override {
    std::copy(x, x + n_, x_.begin());
    t_ = t1;
    ++restarts_;
    steps_ += steps;
    evals_ += 4 * steps;
  }

 private:
  void step(double t, double h) {
    const int n = n_;
    f_(t, x_.data(), k1_.data(), user_);
    for (int i = 0; i < n; ++i) tmp_[i] = x_[i] + 0.5 * h * k1_[i];
    f_(t + 0.5 * h, tmp_.data(), k2_.data(), user_);
    for (int i = 0; i < n; ++i) tmp_[i] = x_[i] + 0.5 * h * k2_[i];
    f_(t + 0.5 * h, tmp_.data(), k3_.data(), user_);
    for (int i = 0; i < n; ++i) tmp_[i] = x_[i] + h * k3_[i];
    f_(t + h, tmp_.data(), k4_.data(), user_);
    for (int i = 0; i < n; ++i) x_[i] += h / 6.0 * (k1_[i] + 2 * k2_[i] + 2 * k3_[i] + k4_[i]);
    ++steps_;
    evals_ += 4;
  }
  double h_max_;
  int n_;
  RhsFunction f_;
  void* user_;
  std::vector<double> x_, k1_, k2_, k3_, k4_, tmp_;
  double t_ = 0;
  long steps_ = 0, evals_ = 0, restarts_ = 0;
  mutable double memo_span_ = std::numeric_limits<double>::quiet_NaN();  // rk4_steps' last span (NaN: none)
  mutable long memo_steps_ = 0;
};

}  // namespace

std::unique_ptr<Integrator> make_integrator(const IntegratorSettings& s, int n, RhsFunction f, void* user) {
  s.validate();
  switch (s.method) {
    case IntegratorMethod::cvode_adams:
    case IntegratorMethod::cvode_bdf: return std::make_unique<CvodeIntegrator>(s, n, f, user);
    case IntegratorMethod::arkode_erk:
    case IntegratorMethod::arkode_rk4: return std::make_unique<ErkIntegrator>(s, n, f, user);
    case IntegratorMethod::rk4: return std::make_unique<Rk4Integrator>(s, n, f, user);
  }
  throw ConfigError("integrator.method: unknown");
}

}  // namespace adcs
