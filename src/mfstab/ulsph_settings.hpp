// Settings of the rate-form updated-Lagrangian SPH (ulsph_rates.hpp): the material, the kernel and
// the optional terms, with PySPH's names and defaults (Debian python3-pysph 1.0b1,
// pysph/sph/solid_mech/basic.py, ElasticSolidsScheme; see tests/pysph/SCHEME.md) in brackets.
//
// Units: Pa, kg/m^3, m; alpha, beta, eta, eps and xsph_eps are dimensionless.
#pragma once

#include "mfstab/sph_kernel.hpp"

#include <string>

namespace mfstab {

/// When the Monaghan viscosity acts on a pair.
enum class ViscositySwitch {
  approaching, // only if v_ab . x_ab < 0 (PySPH's MonaghanArtificialViscosity)
  always       // on every pair (LAMMPS smd's unswitched form)
};
std::string to_string(ViscositySwitch s);
ViscositySwitch viscosity_switch_from_string(const std::string& name);

struct UlsphSettings {
  // material: isothermal EOS p = c0^2 (rho - rho_ref), Hooke's deviatoric rate with G
  double youngs_modulus = 2.0e6;     // [E] Pa (PySPH's default 0 means no elasticity: not allowed)
  double poisson_ratio = 0.3975;     // [nu]
  double reference_density = 1000.0; // [rho_ref] kg/m^3

  // kernel: h = hdx * spacing, support and C_d as kernel_code defines them (kernel_convention.hpp)
  WeightKind kernel = WeightKind::cubic;      // [CubicSpline]
  KernelCode kernel_code = KernelCode::pysph; // whose convention: PySPH's support 2h
  double hdx = 1.3;                           // h / dx (PySPH's examples: 1.3, 1.5; no default)
  double spacing = 0.002;                     // dx (m): the particle spacing h and W(dp) refer to

  // Monaghan's artificial stress R = -eps sigma+ / rho^2, weighted by f^n, f = W(r) / W(dp)
  double artificial_stress_eps = 0.3; // [artificial_stress_eps]; 0 = off
  int artificial_stress_exponent = 4; // [n]
  double deltap_over_dx = 1.0;        // dp / dx ([wdeltap] = W(dp): the examples' W(dx))

  // Monaghan's artificial viscosity Pi = (-alpha c mu + beta mu^2) / rho_ab
  double alpha = 1.0;      // [alpha]; 0 (with beta = 0) = off
  double beta = 1.0;       // [beta]
  double eta = 0.1;        // mu's regularisation eta^2 h^2 (PySPH: EPS = 0.01 h^2)
  double sound_speed = 0.; // c of the viscosity (m/s); 0 = PySPH's cs = sqrt(K / rho_ref)
  ViscositySwitch viscosity_switch = ViscositySwitch::approaching;

  // XSPH: dx/dt = v - xsph_eps sum_b m_b / rho_ab v_ab W_ab
  double xsph_eps = 0.5; // [xsph_eps]; 0 = off

  /// InvalidInput naming the value and the allowed range: E <= 0, nu outside (-1, 0.5),
  /// rho_ref <= 0, hdx <= 0, spacing <= 0, a kernel the code lacks, eps < 0, n < 1, dp outside (0, support)
  /// with eps > 0, alpha, beta, eta or xsph_eps < 0, sound_speed < 0, any value not finite.
  void validate() const;

  double smoothing_length() const { return hdx * spacing; } // h (m)
  double shear_modulus() const;                             // G = E / (2 (1 + nu)) (Pa)
  double bulk_modulus() const;                              // K = E / (3 (1 - 2 nu)) (Pa)
  double bulk_sound_speed() const;                          // c0 = sqrt(K / rho_ref) (m/s)
  double longitudinal_speed() const;                        // sqrt((K + 4G/3) / rho_ref)
  double viscosity_sound_speed() const;                     // sound_speed or c0 (m/s)
  SphKernel sph_kernel(int dim) const;                      // W of this setting
  double support_in_h() const;                              // s of the kernel (support radius / h)
  double kernel_at_deltap(int dim) const;                   // W(dp) (1/m^d)
  bool artificial_stress_on() const { return artificial_stress_eps > 0.0; }
  bool viscosity_on() const { return alpha > 0.0 || beta > 0.0; }
};

} // namespace mfstab
