// `mfstab point` (mfstab's own discretisation): the critical time step of the solver's leapfrog,
// dt_crit = 2 / omega_max over the sampled Brillouin zone (analysis/mfstab/critical_step.hpp),
// and with --dt the share of it that step uses (code_time_steps.hpp). A state with a growing mode
// has no stable step: said so, with 2 / omega_max still given for its oscillating modes.
#pragma once

#include "mfstab/stability.hpp"

#include <nlohmann/json.hpp>

namespace mfstab::cli {

/// Prints the critical-step lines to stdout; returns them as the record's "time_step" object.
/// dt (s) = 0: none given. Nothing for a degenerate state (an empty object).
template <int dim>
nlohmann::json report_leapfrog_step(const StateResult<dim>& result, double dt);

} // namespace mfstab::cli
