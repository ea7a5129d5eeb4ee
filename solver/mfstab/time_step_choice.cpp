#include "mfstab/time_step_choice.hpp"

#include "mfstab/time_step.hpp"

#include <algorithm>

namespace mfstab {

template <int dim>
double choose_time_step(ParticleSystem<dim>& sys, const Eigen::VectorXd& x, double density,
                        const RunSettings& rs, double omega_hint, double growth,
                        nlohmann::json& info) {
  const TimeStepEstimate est = estimate_time_step<dim>(sys, x, density);
  const double omega_max = std::max(est.omega_max, omega_hint);
  const double dt_crit = 2.0 / omega_max;
  info["time_step"] = {{"omega_max_power_iteration_rad_s", est.omega_max},
                       {"omega_max_dispersion_rad_s", omega_hint},
                       {"power_iterations", est.iterations},
                       {"dt_critical_s", dt_crit},
                       {"dt_cfl_s", est.dt_cfl}};
  double dt = rs.dt > 0.0 ? rs.dt : rs.dt_safety * dt_crit;
  if (rs.dt == 0.0 && growth > 0.0) dt = std::min(dt, 0.05 / growth);
  if (rs.dt > 0.0 && dt > dt_crit && !rs.force_dt)
    throw InvalidInput("run.dt = " + num(dt) + " s exceeds the critical step 2/omega_max = " +
                       num(dt_crit) + " s (omega_max = " + num(omega_max) +
                       " rad/s): the central-difference scheme would be unstable; set run.force_dt "
                       "= true to run anyway");
  info["time_step"]["dt_s"] = dt;
  return dt;
}

template double choose_time_step<1>(ParticleSystem<1>&, const Eigen::VectorXd&, double,
                                    const RunSettings&, double, double, nlohmann::json&);
template double choose_time_step<2>(ParticleSystem<2>&, const Eigen::VectorXd&, double,
                                    const RunSettings&, double, double, nlohmann::json&);
template double choose_time_step<3>(ParticleSystem<3>&, const Eigen::VectorXd&, double,
                                    const RunSettings&, double, double, nlohmann::json&);

} // namespace mfstab
