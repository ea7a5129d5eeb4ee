#include "mfstab/numerics/gsl_status.hpp"

#include "mfstab/numerics/numerical_failure.hpp"
#include "mfstab/types.hpp"

#include <gsl/gsl_errno.h>

#include <cmath>
#include <mutex>

namespace mfstab::numerics {

namespace {

thread_local std::string last_gsl_reason;

void record_gsl_error(const char* reason, const char* file, int line, int /*gsl_errno*/) {
  last_gsl_reason = std::string(reason) + " [" + file + ":" + std::to_string(line) + "]";
}

} // namespace

void prepare_gsl() {
  static std::once_flag installed;
  std::call_once(installed, [] { gsl_set_error_handler(&record_gsl_error); });
  last_gsl_reason.clear();
}

void throw_on_gsl_status(int status, const std::string& what) {
  if (status == GSL_SUCCESS) return;
  const std::string reason = last_gsl_reason.empty() ? "no reason given" : last_gsl_reason;
  throw NumericalFailure(what + ": " + reason + " (GSL status " + std::to_string(status) + ": " +
                         gsl_strerror(status) + ")");
}

double call_for_gsl(double x, void* params) {
  auto* c = static_cast<CallContext*>(params);
  if (c->error) return std::nan("");
  try {
    ++c->evaluations;
    const double y = c->function->f(x);
    if (!std::isfinite(y))
      throw NumericalFailure("function '" + c->function->name + "' is " + num(y) +
                             " at x = " + num(x));
    return y;
  } catch (...) {
    c->error = std::current_exception();
    return std::nan("");
  }
}

void finish_gsl_call(const CallContext& context, int status, const std::string& what) {
  if (context.error) std::rethrow_exception(context.error);
  throw_on_gsl_status(status, what);
}

} // namespace mfstab::numerics
