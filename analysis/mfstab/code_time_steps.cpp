#include "mfstab/code_time_steps.hpp"

#include "mfstab/types.hpp"

#include <algorithm>
#include <cmath>

namespace mfstab {

namespace {

void require_positive(const std::string& name, double value, const std::string& unit) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw InvalidInput(name + " = " + num(value) + unit + ": allowed > 0 and finite");
}

void require_factor(const std::string& name, double value) {
  if (!(value > 0.0 && value <= 1.0))
    throw InvalidInput(name + " = " + num(value) + ": allowed (0, 1]");
}

} // namespace

double lammps_adjust_dt_step(double s_fact, double support_radius, double longitudinal_speed) {
  require_factor("s_fact", s_fact);
  require_positive("support radius h", support_radius, " m");
  require_positive("longitudinal speed c", longitudinal_speed, " m/s");
  return s_fact * support_radius / longitudinal_speed;
}

double sphinxsys_acoustic_step(double cfl, double smoothing_length, double bulk_speed,
                               double max_speed, double max_acceleration) {
  require_factor("CFL", cfl);
  require_positive("smoothing length h", smoothing_length, " m");
  require_positive("bulk sound speed c0", bulk_speed, " m/s");
  if (!(max_speed >= 0.0) || !std::isfinite(max_speed))
    throw InvalidInput("largest speed |v| = " + num(max_speed) + " m/s: allowed >= 0");
  if (!(max_acceleration >= 0.0) || !std::isfinite(max_acceleration))
    throw InvalidInput("largest acceleration |a| = " + num(max_acceleration) +
                       " m/s^2: allowed >= 0");
  double dt = smoothing_length / (bulk_speed + max_speed);
  if (max_acceleration > 0.0) dt = std::min(dt, std::sqrt(smoothing_length / max_acceleration));
  return cfl * dt;
}

double pysph_fixed_step(double dt) {
  require_positive("dt", dt, " s");
  return dt;
}

double critical_step_fraction(double dt, double critical_dt) {
  require_positive("dt", dt, " s");
  if (!(critical_dt >= 0.0))
    throw InvalidInput("critical step = " + num(critical_dt) + " s: allowed >= 0");
  return critical_dt > 0.0 ? dt / critical_dt : 0.0;
}

std::string critical_step_usage(const std::string& rule, double dt, double critical_dt) {
  const double fraction = critical_step_fraction(dt, critical_dt);
  const std::string head = rule + " gives dt = " + num(dt) + " s: ";
  if (fraction == 0.0) return head + "no time step is stable (a root grows for every dt)";
  return head + "it uses " + num(100.0 * fraction) +
         " % of the critical step (dt_crit = " + num(critical_dt) + " s)" +
         (fraction > 1.0 ? ", beyond it: the run blows up" : "");
}

} // namespace mfstab
