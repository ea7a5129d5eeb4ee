// The growth rate of a Bloch wave from its eigenvalue (paper section 2.3).
//
// rho0 V0 omega^2 g = D(k) g (eq. 9): with mu an eigenvalue of D(k) and m = rho0 V0,
// omega^2 = mu / m; of the two roots omega the one with Im omega > 0 grows like exp(gamma t),
//   gamma = Im omega = sqrt((|mu| - Re mu) / (2 m))     (1/s),
// zero for a real non-negative mu (a stable wave). With mass = 1, mu is omega^2 itself (rad^2/s^2).
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>

namespace mfstab {

/// Eq. 9 solved for the growth: gamma = sqrt((|mu| - Re mu) / (2 mass)) (1/s); mu in Pa m^(dim-2),
/// mass in kg m^(dim-3).
inline double growth_rate(std::complex<double> mu, double mass = 1.0) {
  return std::sqrt(std::max(0.0, 0.5 * (std::abs(mu) - mu.real()) / mass));
}

} // namespace mfstab
