#include "mfstab/numerics/quadrature.hpp"

#include "mfstab/numerics/gsl_status.hpp"
#include "mfstab/numerics/numerical_failure.hpp"
#include "mfstab/types.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <cmath>
#include <memory>

namespace mfstab {

namespace {

struct WorkspaceDeleter {
  void operator()(gsl_integration_workspace* w) const { gsl_integration_workspace_free(w); }
  void operator()(gsl_integration_qawo_table* t) const { gsl_integration_qawo_table_free(t); }
};

void check_arguments(const Integrand& f, double a, double b, const QuadratureTolerance& t) {
  if (!f.f) throw InvalidInput("integrand '" + f.name + "' has no function");
  if (!(std::isfinite(a) && std::isfinite(b)))
    throw InvalidInput("integral of '" + f.name + "' over [" + num(a) + ", " + num(b) +
                       "]: the limits must be finite");
  if (!(t.absolute >= 0.0) || !(t.relative >= 0.0) || t.max_intervals < 1)
    throw InvalidInput("quadrature tolerance absolute = " + num(t.absolute) + ", relative = " +
                       num(t.relative) + ", max_intervals = " + std::to_string(t.max_intervals) +
                       ": both must be >= 0 and max_intervals >= 1");
}

std::string describe(const char* routine, const Integrand& f, double a, double b,
                     const QuadratureTolerance& t) {
  return std::string("GSL ") + routine + ": integral of '" + f.name + "' over [" + num(a) + ", " +
         num(b) + "] (absolute tolerance " + num(t.absolute) + ", relative " + num(t.relative) +
         ", at most " + std::to_string(t.max_intervals) + " subintervals)";
}

QuadratureResult finish(const numerics::CallContext& c, int status, double value, double error,
                        const std::string& what) {
  numerics::finish_gsl_call(c, status, what);
  return {value, error, c.evaluations};
}

std::unique_ptr<gsl_integration_workspace, WorkspaceDeleter> workspace(std::size_t n,
                                                                       const std::string& what) {
  std::unique_ptr<gsl_integration_workspace, WorkspaceDeleter> w(
      gsl_integration_workspace_alloc(n));
  if (!w) numerics::throw_on_gsl_status(GSL_ENOMEM, what);
  return w;
}

} // namespace

QuadratureResult integrate(const Integrand& f, double a, double b,
                           const QuadratureTolerance& tolerance) {
  check_arguments(f, a, b, tolerance);
  numerics::prepare_gsl();
  const std::string what = describe("qag", f, a, b, tolerance);
  auto w = workspace(tolerance.max_intervals, what);
  numerics::CallContext context{&f};
  gsl_function g{&numerics::call_for_gsl, &context};
  double value = 0.0, error = 0.0;
  const int status =
      gsl_integration_qag(&g, a, b, tolerance.absolute, tolerance.relative, tolerance.max_intervals,
                          GSL_INTEG_GAUSS61, w.get(), &value, &error);
  return finish(context, status, value, error, what);
}

QuadratureResult integrate_pieces(const Integrand& f, const std::vector<double>& breakpoints,
                                  const QuadratureTolerance& tolerance) {
  if (breakpoints.size() < 2)
    throw InvalidInput("integral of '" + f.name + "' over " + std::to_string(breakpoints.size()) +
                       " breakpoints: at least two (the limits) are needed");
  QuadratureResult sum;
  for (std::size_t i = 0; i + 1 < breakpoints.size(); ++i) {
    const QuadratureResult piece = integrate(f, breakpoints[i], breakpoints[i + 1], tolerance);
    sum.value += piece.value;
    sum.error_estimate += piece.error_estimate;
    sum.evaluations += piece.evaluations;
  }
  return sum;
}

QuadratureResult integrate_oscillatory(const Integrand& f, double a, double b, double omega,
                                       Oscillation weight, const QuadratureTolerance& tolerance) {
  check_arguments(f, a, b, tolerance);
  if (!(b > a) || !std::isfinite(omega))
    throw InvalidInput("oscillatory integral of '" + f.name + "' over [" + num(a) + ", " + num(b) +
                       "] at omega = " + num(omega) + ": needs a < b and a finite omega");
  numerics::prepare_gsl();
  const char* routine = weight == Oscillation::cosine ? "qawo (cos)" : "qawo (sin)";
  const std::string what = describe(routine, f, a, b, tolerance) + " at omega = " + num(omega);
  auto w = workspace(tolerance.max_intervals, what);
  // 20 bisection levels of Chebyshev moments: subintervals down to (b - a) / 2^20
  std::unique_ptr<gsl_integration_qawo_table, WorkspaceDeleter> table(
      gsl_integration_qawo_table_alloc(
          omega, b - a, weight == Oscillation::cosine ? GSL_INTEG_COSINE : GSL_INTEG_SINE, 20));
  if (!table) numerics::throw_on_gsl_status(GSL_ENOMEM, what);
  numerics::CallContext context{&f};
  gsl_function g{&numerics::call_for_gsl, &context};
  double value = 0.0, error = 0.0;
  const int status =
      gsl_integration_qawo(&g, a, tolerance.absolute, tolerance.relative, tolerance.max_intervals,
                           w.get(), table.get(), &value, &error);
  return finish(context, status, value, error, what);
}

} // namespace mfstab
