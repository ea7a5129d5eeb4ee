#include "mfstab/numerics/bracketed_root.hpp"

#include "mfstab/numerics/gsl_status.hpp"
#include "mfstab/numerics/numerical_failure.hpp"
#include "mfstab/types.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <memory>
#include <string>

namespace mfstab {

namespace {

struct SolverDeleter {
  void operator()(gsl_root_fsolver* s) const { gsl_root_fsolver_free(s); }
};

} // namespace

RootResult find_root_bracketed(const NamedFunction& f, double lo, double hi, double x_absolute,
                               double x_relative, std::size_t max_iterations) {
  const std::string what =
      "GSL Brent root of '" + f.name + "' in [" + num(lo) + ", " + num(hi) + "]";
  if (!f.f) throw InvalidInput(what + ": no function");
  if (!(lo < hi) || !(x_absolute >= 0.0) || !(x_relative >= 0.0) ||
      !(x_absolute + x_relative > 0.0))
    throw InvalidInput(what + " to x_absolute = " + num(x_absolute) + ", x_relative = " +
                       num(x_relative) + ": needs lo < hi, tolerances >= 0 and not both 0");
  numerics::prepare_gsl();
  numerics::CallContext context{&f};
  gsl_function g{&numerics::call_for_gsl, &context};
  const double f_lo = numerics::call_for_gsl(lo, &context);
  const double f_hi = numerics::call_for_gsl(hi, &context);
  numerics::finish_gsl_call(context, GSL_SUCCESS, what);
  if (f_lo * f_hi > 0.0)
    throw InvalidInput(what + ": f = " + num(f_lo) + " and " + num(f_hi) +
                       " at the ends have one sign, so they bracket no root");
  if (f_lo == 0.0) return {lo, lo, lo, 0};
  if (f_hi == 0.0) return {hi, hi, hi, 0};
  std::unique_ptr<gsl_root_fsolver, SolverDeleter> solver(
      gsl_root_fsolver_alloc(gsl_root_fsolver_brent));
  if (!solver) numerics::throw_on_gsl_status(GSL_ENOMEM, what);
  int status = gsl_root_fsolver_set(solver.get(), &g, lo, hi);
  numerics::finish_gsl_call(context, status, what);
  RootResult r;
  for (r.iterations = 1; r.iterations <= max_iterations; ++r.iterations) {
    status = gsl_root_fsolver_iterate(solver.get());
    numerics::finish_gsl_call(context, status, what);
    r.x = gsl_root_fsolver_root(solver.get());
    r.lo = gsl_root_fsolver_x_lower(solver.get());
    r.hi = gsl_root_fsolver_x_upper(solver.get());
    status = gsl_root_test_interval(r.lo, r.hi, x_absolute, x_relative);
    if (status == GSL_SUCCESS) return r;
    if (status != GSL_CONTINUE) numerics::finish_gsl_call(context, status, what);
  }
  throw NumericalFailure(what + ": bracket still [" + num(r.lo) + ", " + num(r.hi) + "] after " +
                         std::to_string(max_iterations) + " iterations");
}

} // namespace mfstab
