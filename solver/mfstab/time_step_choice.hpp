// The time step of a run: dt = dt_safety * 2 / omega_max (or run.dt as given), and at most
// 0.05 / growth so that an instability's growth is resolved (the central difference turns
// exp(gamma dt) into r + 1/r = 2 + (gamma dt)^2, 0.01 % slower here).
//
// omega_max is the larger of the power iteration on the system (time_step.hpp) and a hint the
// caller may know better (the dispersion analysis' largest |omega| over the zone, for a periodic
// patch). A given run.dt above the critical step 2 / omega_max is refused unless run.force_dt.
#pragma once

#include "mfstab/particle_system.hpp"
#include "mfstab/scene_settings.hpp"

#include <nlohmann/json.hpp>

namespace mfstab {

/// dt (s) at positions x; records the estimate under info["time_step"].
/// omega_hint (rad/s) and growth (1/s) may be 0 (none known).
template <int dim>
double choose_time_step(ParticleSystem<dim>& sys, const Eigen::VectorXd& x, double density,
                        const RunSettings& rs, double omega_hint, double growth,
                        nlohmann::json& info);

} // namespace mfstab
