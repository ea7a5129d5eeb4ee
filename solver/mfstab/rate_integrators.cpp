#include "mfstab/rate_integrators.hpp"

#include "mfstab/types.hpp"

#include <cmath>

namespace mfstab {

namespace {

double checked_step(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw InvalidInput("time step dt = " + num(dt) + " s: must be positive and finite");
  return dt;
}

} // namespace

Epec::Epec(double dt) : dt_(checked_step(dt)) {}

void Epec::advance(FirstOrderSystem& system, RateState& s) const {
  Eigen::VectorXd rate, half;
  system.rate(s.t, s.y, rate);
  half = s.y + 0.5 * dt_ * rate;
  system.after_stage(half);
  system.rate(s.t + 0.5 * dt_, half, rate);
  s.y += dt_ * rate;
  system.after_stage(s.y);
  ++s.step;
  s.t = s.step * dt_;
}

RateLeapfrog::RateLeapfrog(double dt, VelocityEstimate estimate)
    : dt_(checked_step(dt)), estimate_(estimate) {}

void RateLeapfrog::start(FirstOrderSystem& system, RateState& s) const {
  s.estimate = s.y;
  system.rate(s.t, s.y, s.kick);
}

void RateLeapfrog::advance(FirstOrderSystem& system, RateState& s) const {
  const std::vector<bool> kicked = system.kicked();
  const int n = system.size();
  const double half = 0.5 * dt_;
  Eigen::VectorXd drift_at = s.y, rate;
  for (int i = 0; i < n; ++i)
    if (kicked[i]) drift_at(i) = s.y(i) + half * s.kick(i); // v_{n+1/2}
  system.rate(s.t + half, drift_at, rate);                  // F_q(q_n, v_{n+1/2})
  Eigen::VectorXd next = drift_at;
  for (int i = 0; i < n; ++i)
    if (!kicked[i])
      next(i) = s.y(i) + dt_ * rate(i);
    else if (estimate_ == VelocityEstimate::extrapolated)
      next(i) += half * s.kick(i);
  system.after_stage(next); // (q_{n+1}, v*_{n+1})
  ++s.step;
  s.t = s.step * dt_;
  system.rate(s.t, next, s.kick); // a_{n+1} = F_v(q_{n+1}, v*_{n+1})
  s.estimate = next;
  for (int i = 0; i < n; ++i)
    if (kicked[i]) next(i) = drift_at(i) + half * s.kick(i);
  s.y = next;
}

} // namespace mfstab
