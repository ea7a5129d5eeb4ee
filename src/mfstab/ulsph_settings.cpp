#include "mfstab/ulsph_settings.hpp"

#include <cmath>
#include <initializer_list>
#include <utility>

namespace mfstab {

std::string to_string(ViscositySwitch s) {
  return s == ViscositySwitch::approaching ? "approaching" : "always";
}

ViscositySwitch viscosity_switch_from_string(const std::string& name) {
  if (name == "approaching") return ViscositySwitch::approaching;
  if (name == "always") return ViscositySwitch::always;
  throw InvalidInput("viscosity switch '" + name + "': allowed are approaching, always");
}

namespace {

void require(bool ok, const std::string& name, double value, const std::string& allowed) {
  if (!ok) throw InvalidInput(name + " = " + num(value) + ": allowed " + allowed);
}

} // namespace

void UlsphSettings::validate() const {
  for (const auto& [name, v] : {std::pair<const char*, double>{"E", youngs_modulus},
                                {"nu", poisson_ratio},
                                {"rho_ref", reference_density},
                                {"hdx", hdx},
                                {"dx", spacing},
                                {"artificial_stress_eps", artificial_stress_eps},
                                {"deltap / dx", deltap_over_dx},
                                {"alpha", alpha},
                                {"beta", beta},
                                {"eta", eta},
                                {"sound speed", sound_speed},
                                {"xsph_eps", xsph_eps}})
    if (!std::isfinite(v)) throw InvalidInput(std::string(name) + " = " + num(v) + ": not finite");
  require(youngs_modulus > 0.0, "E", youngs_modulus, "> 0 Pa");
  require(poisson_ratio > -1.0 && poisson_ratio < 0.5, "nu", poisson_ratio, "(-1, 0.5)");
  require(reference_density > 0.0, "rho_ref", reference_density, "> 0 kg/m^3");
  require(hdx > 0.0, "hdx", hdx, "> 0");
  require(spacing > 0.0, "dx", spacing, "> 0 m");
  const double s = support_in_h(); // InvalidInput if the code has no such kernel
  require(artificial_stress_eps >= 0.0, "artificial_stress_eps", artificial_stress_eps,
          ">= 0 (0 = off)");
  if (artificial_stress_exponent < 1)
    throw InvalidInput("artificial stress exponent n = " +
                       std::to_string(artificial_stress_exponent) + ": allowed n >= 1");
  if (artificial_stress_on())
    require(deltap_over_dx > 0.0 && deltap_over_dx < s * hdx, "deltap / dx", deltap_over_dx,
            "(0, " + num(s * hdx) + "): W(dp) must be positive inside the support");
  require(alpha >= 0.0, "alpha", alpha, ">= 0");
  require(beta >= 0.0, "beta", beta, ">= 0");
  require(eta >= 0.0, "eta", eta, ">= 0");
  require(sound_speed >= 0.0, "sound speed", sound_speed, ">= 0 m/s (0 = sqrt(K / rho_ref))");
  require(xsph_eps >= 0.0, "xsph_eps", xsph_eps, ">= 0 (0 = off)");
}

double UlsphSettings::shear_modulus() const {
  return youngs_modulus / (2.0 * (1.0 + poisson_ratio));
}

double UlsphSettings::bulk_modulus() const {
  return youngs_modulus / (3.0 * (1.0 - 2.0 * poisson_ratio));
}

double UlsphSettings::bulk_sound_speed() const {
  return std::sqrt(bulk_modulus() / reference_density);
}

double UlsphSettings::longitudinal_speed() const {
  return std::sqrt((bulk_modulus() + 4.0 * shear_modulus() / 3.0) / reference_density);
}

double UlsphSettings::viscosity_sound_speed() const {
  return sound_speed > 0.0 ? sound_speed : bulk_sound_speed();
}

SphKernel UlsphSettings::sph_kernel(int dim) const {
  return SphKernel(kernel_code, kernel, smoothing_length(), dim);
}

double UlsphSettings::support_in_h() const {
  return kernel_convention(kernel_code, kernel).support_in_h;
}

double UlsphSettings::kernel_at_deltap(int dim) const {
  return sph_kernel(dim).value(deltap_over_dx * spacing);
}

} // namespace mfstab
