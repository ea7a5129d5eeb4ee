// Bessel functions of the first kind, J_nu(x), for x >= 0 (GSL's special functions, with their
// status checked: an argument outside GSL's range or a loss of accuracy throws NumericalFailure).
//
//   bessel_j0(x) = J_0(x),  bessel_j1(x) = J_1(x),  bessel_jnu(nu, x) = J_nu(x), nu >= 0 real.
//
// J_0 is the kernel of the 2D radial Fourier transform (Hankel transform of order 0).
#pragma once

namespace mfstab {

double bessel_j0(double x);
double bessel_j1(double x);
/// nu >= 0 and x >= 0 (InvalidInput otherwise).
double bessel_jnu(double nu, double x);

} // namespace mfstab
