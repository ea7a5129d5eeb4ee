// GSL behind the project's interfaces: GSL never aborts the program, and every GSL status comes
// back as a NumericalFailure. Internal to src/mfstab/numerics/*.cpp; no GSL type appears here.
//
// GSL's default error handler prints and calls abort(). On the first use of any wrapper,
// prepare_gsl() replaces it, once for the process (std::call_once, so threads may race to it), by
// a handler that only records GSL's reason, file and line for the calling thread (thread_local)
// and returns, so that the routine returns its status as with gsl_set_error_handler_off(), and the
// wrapper can still quote GSL's specific reason ("roundoff error prevents tolerance from being
// achieved") rather than the generic gsl_strerror() text.
#pragma once

#include "mfstab/numerics/named_function.hpp"

#include <cstddef>
#include <exception>
#include <string>

namespace mfstab::numerics {

/// Installs the recording, non-aborting handler (once) and clears the calling thread's last reason.
void prepare_gsl();

/// Throws NumericalFailure "<what>: <GSL's reason> (GSL status <n>: <gsl_strerror>)" unless
/// status == GSL_SUCCESS (0).
void throw_on_gsl_status(int status, const std::string& what);

/// What a GSL callback needs: the function, a count of its calls, and the first exception it
/// raised. C frames must not be unwound, so the callback stores the exception and returns NaN;
/// the wrapper rethrows it after GSL returns (before looking at GSL's status).
struct CallContext {
  explicit CallContext(const NamedFunction* f) : function(f) {}
  const NamedFunction* function;
  std::size_t evaluations = 0;
  std::exception_ptr error;
};

/// The gsl_function callback: f(x) of the CallContext* `params`; a non-finite value becomes a
/// NumericalFailure naming the function and x.
double call_for_gsl(double x, void* params);

/// Rethrows the function's own exception, else throw_on_gsl_status(status, what).
void finish_gsl_call(const CallContext& context, int status, const std::string& what);

} // namespace mfstab::numerics
