#include "point_time_step.hpp"

#include "mfstab/code_time_steps.hpp"
#include "mfstab/critical_step.hpp"

#include <iostream>

namespace mfstab::cli {

template <int dim>
nlohmann::json report_leapfrog_step(const StateResult<dim>& r, double dt) {
  if (r.verdict == Verdict::degenerate || !(r.max_omega > 0.0)) return nlohmann::json::object();
  const double oscillating = leapfrog_critical_step(r.max_omega);
  const bool grows = r.verdict == Verdict::unstable;
  const double critical = grows ? 0.0 : oscillating;
  std::cout << "critical dt, leapfrog (mfstab's solver): ";
  if (grows)
    std::cout << "none: a mode grows (Im omega = " << fmt(r.growth_rate)
              << " 1/s) for every dt; 2/omega_max = " << fmt(oscillating)
              << " s bounds the oscillating modes\n";
  else
    std::cout << "2/omega_max = " << fmt(critical) << " s (omega_max = " << fmt(r.max_omega)
              << " rad/s over the sampled zone)\n";
  nlohmann::json j{{"integrator", "leapfrog (central difference)"},
                   {"rule", "dt_crit = 2 / omega_max"},
                   {"omega_max_rad_per_s", r.max_omega},
                   {"critical_dt_s", critical},
                   {"unstable_for_every_dt", grows}};
  if (dt > 0.0) {
    std::cout << critical_step_usage("the given --dt", dt, critical) << "\n";
    j["dt_s"] = dt;
    j["dt_over_critical"] = critical_step_fraction(dt, critical);
  }
  return j;
}

template nlohmann::json report_leapfrog_step<2>(const StateResult<2>&, double);
template nlohmann::json report_leapfrog_step<3>(const StateResult<3>&, double);

} // namespace mfstab::cli
