// Scene kind bar: a 1D bar of [bar] cells cells of spacing h, at rest, carrying a Gaussian velocity
// pulse v(X) = velocity exp(-((X - centre L) / width)^2) ([pulse] velocity in m/s, width in h,
// centre as a fraction of the length L). The observer measures the right-going pulse's speed
// against the small-strain uniaxial-strain continuum speed c = sqrt(A_1111(I) / rho0).
#pragma once

#include "mfstab/scene_settings.hpp"
#include "mfstab/scene_setup.hpp"

#include <nlohmann/json.hpp>

namespace mfstab {

/// The keys of a bar scene beyond [run].
struct BarSettings {
  DiscretisationSpec spec;
  Material material;
  long cells = 400;
  double velocity = 1e-3; // m/s, the pulse's peak
  double width = 0.0;     // m (pulse.width in h)
  double centre = 0.2;    // fraction of the length
};

/// Reads and checks the bar's keys (InvalidInput naming the key and the allowed range).
BarSettings read_bar_settings(const Scene& s);

/// The bar's system, its observer and the pulse's initial state (no time step yet).
SceneSetup<1> build_bar(const BarSettings& b);

/// build_bar, dt and the end time (0.6 L / c); records the bar and the time step in info.
SceneSetup<1> setup_bar(const BarSettings& b, const RunSettings& rs, nlohmann::json& info);

} // namespace mfstab
