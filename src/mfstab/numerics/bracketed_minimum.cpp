#include "mfstab/numerics/bracketed_minimum.hpp"

#include "mfstab/numerics/gsl_status.hpp"
#include "mfstab/numerics/numerical_failure.hpp"
#include "mfstab/types.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>

#include <memory>
#include <string>

namespace mfstab {

namespace {

struct MinimizerDeleter {
  void operator()(gsl_min_fminimizer* s) const { gsl_min_fminimizer_free(s); }
};

} // namespace

MinimumResult find_minimum_bracketed(const NamedFunction& f, double lo, double guess, double hi,
                                     double x_absolute, double x_relative,
                                     std::size_t max_iterations) {
  const std::string what = "GSL Brent minimum of '" + f.name + "' in [" + num(lo) + ", " + num(hi) +
                           "] from " + num(guess);
  if (!f.f) throw InvalidInput(what + ": no function");
  if (!(lo < guess && guess < hi) || !(x_absolute >= 0.0) || !(x_relative >= 0.0) ||
      !(x_absolute + x_relative > 0.0))
    throw InvalidInput(what + " to x_absolute = " + num(x_absolute) + ", x_relative = " +
                       num(x_relative) + ": needs lo < guess < hi, tolerances >= 0 and not both 0");
  numerics::prepare_gsl();
  numerics::CallContext context{&f};
  gsl_function g{&numerics::call_for_gsl, &context};
  const double f_lo = numerics::call_for_gsl(lo, &context);
  const double f_guess = numerics::call_for_gsl(guess, &context);
  const double f_hi = numerics::call_for_gsl(hi, &context);
  numerics::finish_gsl_call(context, GSL_SUCCESS, what);
  if (!(f_guess < f_lo && f_guess < f_hi))
    throw InvalidInput(what + ": f = " + num(f_lo) + ", " + num(f_guess) + ", " + num(f_hi) +
                       " does not enclose a minimum (the middle value must be the lowest)");
  std::unique_ptr<gsl_min_fminimizer, MinimizerDeleter> minimizer(
      gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent));
  if (!minimizer) numerics::throw_on_gsl_status(GSL_ENOMEM, what);
  int status =
      gsl_min_fminimizer_set_with_values(minimizer.get(), &g, guess, f_guess, lo, f_lo, hi, f_hi);
  numerics::finish_gsl_call(context, status, what);
  MinimumResult m;
  for (m.iterations = 1; m.iterations <= max_iterations; ++m.iterations) {
    status = gsl_min_fminimizer_iterate(minimizer.get());
    numerics::finish_gsl_call(context, status, what);
    m.x = gsl_min_fminimizer_x_minimum(minimizer.get());
    m.value = gsl_min_fminimizer_f_minimum(minimizer.get());
    status =
        gsl_min_test_interval(gsl_min_fminimizer_x_lower(minimizer.get()),
                              gsl_min_fminimizer_x_upper(minimizer.get()), x_absolute, x_relative);
    if (status == GSL_SUCCESS) return m;
    if (status != GSL_CONTINUE) numerics::finish_gsl_call(context, status, what);
  }
  throw NumericalFailure(what + ": not converged after " + std::to_string(max_iterations) +
                         " iterations (best x = " + num(m.x) + ")");
}

} // namespace mfstab
