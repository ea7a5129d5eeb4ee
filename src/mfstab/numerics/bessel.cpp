#include "mfstab/numerics/bessel.hpp"

#include "mfstab/numerics/gsl_status.hpp"
#include "mfstab/types.hpp"

#include <gsl/gsl_sf_bessel.h>

#include <string>

namespace mfstab {

namespace {

// The message is built only on failure: J_0 is evaluated inside quadrature loops.
template <class Describe>
double checked(int status, const gsl_sf_result& r, Describe describe) {
  if (status != 0) numerics::throw_on_gsl_status(status, "GSL " + describe());
  return r.val;
}

} // namespace

double bessel_j0(double x) {
  numerics::prepare_gsl();
  gsl_sf_result r;
  return checked(gsl_sf_bessel_J0_e(x, &r), r, [&] { return "J_0(" + num(x) + ")"; });
}

double bessel_j1(double x) {
  numerics::prepare_gsl();
  gsl_sf_result r;
  return checked(gsl_sf_bessel_J1_e(x, &r), r, [&] { return "J_1(" + num(x) + ")"; });
}

double bessel_jnu(double nu, double x) {
  if (!(nu >= 0.0) || !(x >= 0.0))
    throw InvalidInput("J_nu(x) with nu = " + num(nu) + ", x = " + num(x) + ": both must be >= 0");
  numerics::prepare_gsl();
  gsl_sf_result r;
  return checked(gsl_sf_bessel_Jnu_e(nu, x, &r), r,
                 [&] { return "J_nu(" + num(x) + ") of order nu = " + num(nu); });
}

} // namespace mfstab
