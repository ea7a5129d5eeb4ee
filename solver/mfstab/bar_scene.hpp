// Scene kind bar: a 1D bar of [bar] cells cells of spacing h, at rest, carrying a Gaussian velocity
// pulse v(X) = velocity exp(-((X - centre L) / width)^2) ([pulse] velocity in m/s, width in h,
// centre as a fraction of the length L). The observer measures the right-going pulse's speed
// against the small-strain uniaxial-strain continuum speed c = sqrt(A_1111(I) / rho0).
#pragma once

#include "mfstab/scene_settings.hpp"
#include "mfstab/scene_setup.hpp"

#include <nlohmann/json.hpp>

namespace mfstab {

/// Reads the bar's keys, builds it and chooses dt and the end time (0.6 L / c); records the bar
/// and the time step in info.
SceneSetup<1> setup_bar(const Scene& s, const RunSettings& rs, nlohmann::json& info);

} // namespace mfstab
