// integrator.hpp — the seam between the simulation and the ODE solvers. SUNDIALS appears only in integrator.cpp.
//
// References: [1] Hindmarsh et al., SUNDIALS CVODE user guide v6 (Adams-Moulton with fixed-point iteration; BDF
//   with Newton and a dense direct solver); [2] Reynolds et al., ARKODE user guide v5 (ERKStep);
//   [3] the classical Runge-Kutta method (fixed step) for cross-checks.
// Methods: cvode_adams (Adams-Moulton, fixed-point), cvode_bdf (BDF, Newton + dense LU), arkode_erk (ERKStep,
//   Dormand-Prince 5(4), first step of each restart = the whole segment), arkode_rk4 (ERKStep with the classical
//   RK4 tableau at a fixed step <= rk4_step), rk4 (our own fixed-step RK4, the independent cross-check).
// Usage: reset(t0, x0) at every input jump (a restart), then advance(t1, x) integrates to exactly t1 (no
// integration past t1: the held inputs end there).
#pragma once
#include <memory>
#include <string>

namespace adcs {

/// dx/dt = f(t, x); `user` is passed through.
using RhsFunction = void (*)(double t, const double* x, double* xdot, void* user);

enum class IntegratorMethod { cvode_adams, cvode_bdf, arkode_erk, arkode_rk4, rk4 };
IntegratorMethod integrator_method_from_string(const std::string& s);  // throws ConfigError
std::string to_string(IntegratorMethod m);

struct IntegratorSettings {
  IntegratorMethod method = IntegratorMethod::rk4;
  double rtol = 1e-10;     // relative tolerance (CVODE / ARKODE)
  double atol = 1e-12;     // absolute tolerance, same units as each state component
  double rk4_step = 0.1;   // s, largest step of the fixed-step methods (arkode_rk4, rk4)
  long max_steps = 100000; // internal steps allowed per advance() call
  void validate() const;   // throws ConfigError
};

struct IntegratorStats {
  long steps = 0;     // internal steps
  long rhs_evals = 0; // right-hand-side evaluations
  long restarts = 0;  // reset() calls
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual void reset(double t0, const double* x0) = 0;
  /// Integrates to t1 and writes x(t1). Throws NumericalError (with t and the solver's reason) on failure.
  virtual void advance(double t1, double* x) = 0;
  virtual IntegratorStats stats() const = 0;
  /// The fixed-step RK4 (method rk4) only, for Plant::advance_lanes: the equal steps advance() takes over a span
  /// (0 for another method or span <= 0), and recording that a reset and an advance(t1) of `steps` such steps
  /// were done outside it and reached x (the same bits): its state, time and counts as if they had been done here.
  virtual long rk4_steps(double span) const { (void)span; return 0; }
  virtual void rk4_done_outside(double t1, const double* x, long steps) { (void)t1; (void)x; (void)steps; }
};

std::unique_ptr<Integrator> make_integrator(const IntegratorSettings& s, int n, RhsFunction f, void* user);

}  // namespace adcs
