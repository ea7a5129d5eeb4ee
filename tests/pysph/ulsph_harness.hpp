// One setting of tests/pysph/periodic_patch.py (the keys of results.json's "settings") as mfstab's
// rate-form SPH, and mfstab's prediction for its zone-boundary modes: used by the prediction
// program (ulsph_prediction.cpp) and by the test against results.json.
#pragma once

#include "mfstab/ulsph_point.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace mfstab::test {

struct HarnessCase {
  UlsphSettings settings;
  double stretch_x = 1.05, stretch_y = 1.0;
  bool reference_lattice = false; // "reference": square before the stretch
  double dt = 0.0;                // s (0: dt_factor dx / c_L)
  double dt_factor = 0.1;
};

/// From the harness's settings (results.json keys: dx, lattice, youngs_modulus, poisson_ratio,
/// rho0, stretch_x, stretch_y, kernel, hdx, eps, n_exp, deltap, alpha, beta, xsph_eps, dt_factor,
/// dt; others ignored). deltap <= 0 switches the artificial stress off (PySPH's wdeltap = -1).
HarnessCase harness_case(const nlohmann::json& settings);

/// The zone-boundary mode of periodic_patch.py called `name` (ulsph_zone_boundary_modes).
const UlsphZoneMode& harness_mode(const std::string& name);

/// Per mode: "rate" (largest Re(lambda) of the mode's two roots), "imag" (its |Im|), "epec_rate"
/// (max ln|1 + z + z^2/2| / dt), "roots" ([Re, Im] each), all in c_L/dx; and the case's dt.
nlohmann::json predict(const HarnessCase& c, const std::vector<std::string>& modes,
                       ViscosityLinearisation how = ViscosityLinearisation::pattern);

} // namespace mfstab::test
